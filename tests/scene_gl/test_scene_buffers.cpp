// Scene buffers exist only when a live pass reads them: the plan, the executor's textures and
// the scene framebuffer's attachments all follow the chain's readers.
#include <glad/gl.h>

#include "engine/graph/plan_text.h"
#include "tests/scene_gl/scene_gl_util.h"

namespace {

using fx::test::renderScene;

std::string box() { return fx::test::samplesDir() + "/Box/Box.gltf"; }

bool planHas(const fx::graph::Plan& plan, const char* name) { return plan.findResource(name) >= 0; }

// The names the plan's scene pass writes.
std::vector<std::string> sceneWrites(const fx::graph::Plan& plan) {
  std::vector<std::string> out;
  const int p = plan.findPass("scene");
  REQUIRE(p >= 0);
  for (int r : plan.passes[size_t(p)].writes) out.push_back(plan.resources[size_t(r)].name);
  return out;
}

GLint attachedTexture(uint32_t fbo, GLenum attachment) {
  GLint name = 0;
  glGetNamedFramebufferAttachmentParameteriv(fbo, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                             &name);
  return name;
}

}  // namespace

TEST_CASE(
    "scene_gl: without velocity readers there is no velocity texture and one attachment "
    "fewer") {
  if (!fx::test::haveSamples()) return;
  auto plain = renderScene(box(), {}, 64, 36);
  REQUIRE_MESSAGE(plain.ok(), fx::errorText(plain));
  auto withVelocity = renderScene(box(), {"velocity"}, 64, 36);
  REQUIRE_MESSAGE(withVelocity.ok(), fx::errorText(withVelocity));

  // The plan: the scene pass writes scene.color only; nothing else exists.
  const fx::graph::Plan& p0 = plain->renderer->plan();
  CHECK(p0.sceneBuffers == std::vector<std::string>{"scene.color"});
  CHECK(sceneWrites(p0) == std::vector<std::string>{"scene.color"});
  CHECK_FALSE(planHas(p0, "scene.velocity"));
  CHECK_FALSE(planHas(p0, "scene.depth"));
  CHECK_FALSE(planHas(p0, "scene.normal"));
  CHECK(plain->renderer->executor().texture("scene.velocity") == 0);
  const fx::graph::Plan& p1 = withVelocity->renderer->plan();
  CHECK(p1.sceneBuffers == std::vector<std::string>{"scene.color", "scene.velocity"});
  CHECK(sceneWrites(p1) == std::vector<std::string>{"scene.color", "scene.velocity"});
  CHECK(withVelocity->renderer->executor().texture("scene.velocity") != 0);
  CHECK(fx::graph::planToText(p1).find("scene buffers: scene.color, scene.velocity") !=
        std::string::npos);

  // The framebuffer: exactly those colour attachments, and a private depth-stencil.
  const fx::gl::SceneFramebuffer& f0 = plain->renderer->sceneRenderer()->framebuffer();
  const fx::gl::SceneFramebuffer& f1 = withVelocity->renderer->sceneRenderer()->framebuffer();
  CHECK(f0.attachments().colorAttachments == 1);
  CHECK(f1.attachments().colorAttachments == 2);
  CHECK(attachedTexture(f0.id(), GL_COLOR_ATTACHMENT1) == 0);
  CHECK(GLuint(attachedTexture(f1.id(), GL_COLOR_ATTACHMENT1)) ==
        withVelocity->renderer->executor().texture("scene.velocity"));
  CHECK(f0.attachments().privateDepthStencil);
  CHECK(f0.privateDepthStencil() != 0);
  CHECK_FALSE(f0.attachments().sceneDepth);

  // The extra output does not change the colour, bit for bit.
  REQUIRE(plain->color.rgba.size() == withVelocity->color.rgba.size());
  CHECK(plain->color.rgba == withVelocity->color.rgba);
}

TEST_CASE("scene_gl: depth, velocity and normal readers get exactly their attachments") {
  if (!fx::test::haveSamples()) return;
  auto all = renderScene(box(), {"depth", "velocity", "normal"}, 64, 36);
  REQUIRE_MESSAGE(all.ok(), fx::errorText(all));
  const fx::graph::Plan& plan = all->renderer->plan();
  CHECK(plan.sceneBuffers ==
        std::vector<std::string>{"scene.color", "scene.depth", "scene.normal", "scene.velocity"});
  const fx::gl::SceneFramebuffer& fbo = all->renderer->sceneRenderer()->framebuffer();
  CHECK(fbo.attachments().colorAttachments == 3);
  CHECK(fbo.attachments().sceneDepth);
  CHECK(fbo.privateDepthStencil() == 0);  // scene.depth is the depth attachment
  fx::gl::Executor& ex = all->renderer->executor();
  CHECK(GLuint(attachedTexture(fbo.id(), GL_DEPTH_ATTACHMENT)) == ex.texture("scene.depth"));
  CHECK(GLuint(attachedTexture(fbo.id(), GL_COLOR_ATTACHMENT1)) == ex.texture("scene.velocity"));
  CHECK(GLuint(attachedTexture(fbo.id(), GL_COLOR_ATTACHMENT2)) == ex.texture("scene.normal"));

  // Normals: unit world-space vectors where there is geometry, 0 elsewhere.
  size_t covered = 0;
  for (size_t k = 0; k < all->normal.rgba.size(); k += 4) {
    const float* n = &all->normal.rgba[k];
    if (all->depth.rgba[k] >= 1.0f) {
      CHECK(n[3] == 0.0f);
      continue;
    }
    ++covered;
    CHECK(n[3] == 1.0f);
    CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == doctest::Approx(1.0).epsilon(2e-3));
  }
  CHECK(covered > 0);
}

TEST_CASE("scene_gl: steady frames allocate and compile nothing") {
  if (!fx::test::haveSamples()) return;
  auto f =
      renderScene(fx::test::samplesDir() + "/BoxAnimated/BoxAnimated.gltf", {"velocity"}, 48, 27);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  fx::gl::Executor& ex = f->renderer->executor();
  const fx::gl::ExecutorStats first = ex.stats();
  for (int k = 1; k <= 3; ++k) f->renderer->renderFrame(k / 60.0, 1.0 / 60.0);
  const fx::gl::ExecutorStats later = ex.stats();
  CHECK(later.textureAllocations == first.textureAllocations);
  CHECK(later.programCompiles == first.programCompiles);
  CHECK(f->renderer->sceneRenderer()->programs() == 1);
  CHECK(f->renderer->sceneRenderer()->stats().draws > 0);
}
