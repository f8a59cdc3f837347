// The copy probe (issue 10, docs/benchmarks.md "Copy path"): times raw compute copies of an
// RGBA16F noise texture in many shapes, to find the fastest way this GPU copies and which part of
// the effect wrapper costs what. Each variant is a compute shader generated from one row of
// kVariants: how it reads (texelFetch with the wrapper's clamp and textureSize, with a clamp to a
// uniform size, unclamped, or imageLoad), the workgroup shape, and how many pixels each thread
// writes (side by side in x, a group width apart so a warp's stores stay coalesced). The
// wrapper's own bounds test and origin offset are a flag. glCopyImageSubData is timed too.
// Each figure is the median of --reps GL_TIME_ELAPSED queries of one dispatch, after warm-up.
//   gpu_copy_probe [--size WxH]... [--reps N] [--json]
#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/gl/context.h"
#include "engine/gl/shader.h"

namespace {

enum class Read { wrapperClamp, uniformClamp, unclamped, imageLoad };
const char* const kReadNames[] = {"fetch+clamp(textureSize)", "fetch+clamp(uniform)",
                                  "fetch unclamped", "imageLoad"};

struct Variant {
  Read read;
  int gx, gy;
  int ppt;       // pixels per thread, in x, a group width apart
  bool wrapper;  // the effect wrapper's bounds test against fx_extent and fx_origin offset
};

// The wrapper today: texelFetch with clamp(textureSize), 8x8 groups, one pixel, bounds + origin.
const Variant kVariants[] = {
    {Read::wrapperClamp, 8, 8, 1, true},   {Read::wrapperClamp, 8, 8, 1, false},
    {Read::unclamped, 8, 8, 1, false},     {Read::imageLoad, 8, 8, 1, false},
    {Read::wrapperClamp, 16, 16, 1, true}, {Read::wrapperClamp, 16, 8, 1, true},
    {Read::wrapperClamp, 32, 8, 1, true},  {Read::wrapperClamp, 32, 4, 1, true},
    {Read::wrapperClamp, 64, 4, 1, true},  {Read::wrapperClamp, 8, 32, 1, true},
    {Read::uniformClamp, 16, 16, 1, true}, {Read::unclamped, 16, 16, 1, true},
    {Read::unclamped, 16, 16, 1, false},   {Read::imageLoad, 16, 16, 1, false},
    {Read::uniformClamp, 32, 8, 1, true},  {Read::imageLoad, 32, 8, 1, false},
    {Read::wrapperClamp, 16, 16, 2, true}, {Read::wrapperClamp, 32, 8, 2, true},
    {Read::wrapperClamp, 16, 16, 4, true}, {Read::wrapperClamp, 32, 8, 4, true},
    {Read::uniformClamp, 16, 16, 2, true}, {Read::uniformClamp, 32, 8, 2, true},
    {Read::imageLoad, 16, 16, 2, false},   {Read::imageLoad, 32, 8, 4, false},
    {Read::wrapperClamp, 8, 8, 2, true},   {Read::wrapperClamp, 8, 8, 4, true},
};

std::string variantName(const Variant& v) {
  return std::string(kReadNames[int(v.read)]) + ", " + std::to_string(v.gx) + "x" +
         std::to_string(v.gy) + ", " + std::to_string(v.ppt) + " px/thread" +
         (v.wrapper ? ", bounds+origin" : "");
}

std::string readExpr(Read r) {
  switch (r) {
    case Read::wrapperClamp:
      return "texelFetch(src, clamp(q, ivec2(0), textureSize(src, 0) - 1), 0)";
    case Read::uniformClamp: return "texelFetch(src, clamp(q, ivec2(0), size - 1), 0)";
    case Read::unclamped: return "texelFetch(src, q, 0)";
    case Read::imageLoad: return "imageLoad(src_image, q)";
  }
  return "";
}

std::string shaderSource(const Variant& v) {
  std::string s = "#version 450 core\nlayout(local_size_x = " + std::to_string(v.gx) +
                  ", local_size_y = " + std::to_string(v.gy) + ") in;\n";
  s += "layout(rgba16f, binding = 0) uniform writeonly image2D dst;\n";
  s += "layout(rgba16f, binding = 1) uniform readonly image2D src_image;\n";
  s += "uniform sampler2D src;\nuniform ivec2 size;\nuniform ivec2 origin;\n";
  s += "void main() {\n  ivec2 g = ivec2(gl_WorkGroupID.xy), l = ivec2(gl_LocalInvocationID.xy);\n";
  s += "  for (int i = 0; i < " + std::to_string(v.ppt) + "; ++i) {\n";
  s += "    ivec2 q = ivec2((g.x * " + std::to_string(v.ppt) + " + i) * " + std::to_string(v.gx) +
       " + l.x, g.y * " + std::to_string(v.gy) + " + l.y);\n";
  s += v.wrapper ? "    if (q.x >= size.x || q.y >= size.y) return;\n    q += origin;\n"
                 : "    if (q.x >= size.x || q.y >= size.y) return;\n";
  s += "    imageStore(dst, q, " + readExpr(v.read) + ");\n  }\n}\n";
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Times `work` `reps` times (after 5 untimed runs), one query each, and returns the median ms.
template <class F>
double timeMs(int reps, F&& work) {
  for (int i = 0; i < 5; ++i) work();
  std::vector<GLuint> q(static_cast<size_t>(reps));
  glCreateQueries(GL_TIME_ELAPSED, GLsizei(reps), q.data());
  for (int i = 0; i < reps; ++i) {
    glBeginQuery(GL_TIME_ELAPSED, q[size_t(i)]);
    work();
    glEndQuery(GL_TIME_ELAPSED);
  }
  std::vector<double> ms;
  for (GLuint id : q) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(id, GL_QUERY_RESULT, &ns);
    ms.push_back(double(ns) * 1e-6);
  }
  glDeleteQueries(GLsizei(reps), q.data());
  return median(ms);
}

GLuint noiseTexture(int w, int h) {
  std::vector<float> pixels(size_t(w) * size_t(h) * 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 4.f);
  for (float& p : pixels) p = u(rng);
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_RGBA16F, w, h);
  glTextureSubImage2D(t, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, pixels.data());
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

struct Row {
  std::string name;
  double ms = 0;
  bool exact = true;  // dst equals src bit for bit afterwards
};

std::vector<uint16_t> halves(GLuint t, int w, int h) {
  std::vector<uint16_t> v(size_t(w) * size_t(h) * 4);
  glGetTextureImage(t, 0, GL_RGBA, GL_HALF_FLOAT, GLsizei(v.size() * 2), v.data());
  return v;
}

// Times `work` and checks that it copied `src` to `dst` exactly (dst is cleared first).
template <class F>
Row measureCopy(const std::string& name, GLuint src, GLuint dst, int w, int h, int reps, F&& work) {
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(dst, 0, GL_RGBA, GL_FLOAT, zero);
  Row row{name, timeMs(reps, work)};
  glFinish();
  row.exact = halves(src, w, h) == halves(dst, w, h);
  return row;
}

std::vector<Row> probeSize(int w, int h, int reps) {
  const GLuint src = noiseTexture(w, h), dst = noiseTexture(w, h);
  std::vector<Row> rows;
  rows.push_back({"glCopyImageSubData", timeMs(reps, [&] {
                    glCopyImageSubData(src, GL_TEXTURE_2D, 0, 0, 0, 0, dst, GL_TEXTURE_2D, 0, 0, 0,
                                       0, w, h, 1);
                  })});
  for (const Variant& v : kVariants) {
    fx::gl::ShaderStage stage{GL_COMPUTE_SHADER, shaderSource(v), variantName(v)};
    auto program = fx::gl::buildProgram(stage);
    if (!program) {
      std::fprintf(stderr, "%s: %s\n", stage.name.c_str(), program.errors()[0].message.c_str());
      continue;
    }
    const GLuint p = program.value();
    glUseProgram(p);
    glUniform2i(glGetUniformLocation(p, "size"), w, h);
    glUniform2i(glGetUniformLocation(p, "origin"), 0, 0);
    glUniform1i(glGetUniformLocation(p, "src"), 0);
    glBindTextureUnit(0, src);
    glBindImageTexture(0, dst, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(1, src, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA16F);
    const int perGroupX = v.gx * v.ppt;
    const GLuint nx = GLuint((w + perGroupX - 1) / perGroupX), ny = GLuint((h + v.gy - 1) / v.gy);
    rows.push_back(measureCopy(variantName(v), src, dst, w, h, reps, [&] {
      glDispatchCompute(nx, ny, 1);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }));
    glDeleteProgram(p);
  }
  glDeleteTextures(1, &src);
  glDeleteTextures(1, &dst);
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<int, int>> sizes;
  int reps = 50;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    int w = 0, h = 0;
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc &&
        std::sscanf(argv[++i], "%dx%d", &w, &h) == 2)
      sizes.push_back({w, h});
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json"))
      json = true;
    else {
      std::fprintf(stderr, "usage: gpu_copy_probe [--size WxH]... [--reps N] [--json]\n");
      return 2;
    }
  }
  if (sizes.empty()) sizes = {{3840, 2160}, {1920, 1080}};
  auto context = fx::gl::HeadlessContext::create({"auto", false});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.errors()[0].message.c_str());
    return 1;
  }
  const fx::gl::ContextInfo& info = context.value()->info();
  if (json)
    std::printf("{\"renderer\": \"%s\", \"sizes\": [\n", info.renderer.c_str());
  else
    std::printf("GL_RENDERER %s; median of %d dispatches\n", info.renderer.c_str(), reps);
  for (size_t s = 0; s < sizes.size(); ++s) {
    const auto [w, h] = sizes[s];
    const double bytes = double(w) * double(h) * 8.0 * 2.0;  // rgba16f read + write
    const std::vector<Row> rows = probeSize(w, h, reps);
    if (json)
      std::printf("%s{\"width\": %d, \"height\": %d, \"rows\": [\n", s ? ",\n" : "", w, h);
    else
      std::printf("\n%dx%d rgba16f -> rgba16f (%.1f MB moved)\n", w, h, bytes * 1e-6);
    for (size_t r = 0; r < rows.size(); ++r) {
      const double gbps = bytes / (rows[r].ms * 1e-3) * 1e-9;
      if (json)
        std::printf("%s  {\"variant\": \"%s\", \"ms\": %.5f, \"gbps\": %.1f, \"exact\": %s}",
                    r ? ",\n" : "", rows[r].name.c_str(), rows[r].ms, gbps,
                    rows[r].exact ? "true" : "false");
      else
        std::printf("  %-60s %8.4f ms %7.0f GB/s%s\n", rows[r].name.c_str(), rows[r].ms, gbps,
                    rows[r].exact ? "" : "  NOT EXACT");
    }
    if (json) std::printf("]}");
  }
  if (json) std::printf("]}\n");
  return 0;
}
