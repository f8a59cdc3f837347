// The scene vertex shader. Rigid draws use their node's world matrix; skinned draws blend joint
// matrices from an SSBO (the node's own transform does not apply, as glTF specifies). With
// velocity, the previous frame's position goes through the previous matrices and camera.
#include "engine/gl/scene/scene_shaders.h"

namespace fx::gl {
namespace {

const char* kVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv0;
layout(location = 4) in vec2 a_uv1;
layout(location = 5) in vec4 a_color;
layout(location = 6) in uvec4 a_joints;
layout(location = 7) in vec4 a_weights;

layout(std430, binding = 1) readonly buffer Joints { mat4 u_joints[]; };

uniform mat4 u_model;
uniform mat4 u_prev_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform mat4 u_prev_view_proj;
uniform int u_attribs;        // 1 tangent, 2 uv0, 4 uv1, 8 colour, 16 skinned
uniform int u_joint_base;     // skinned: this frame's first joint in u_joints
uniform int u_prev_joint_base;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv0;
out vec2 v_uv1;
out vec4 v_color;
#ifdef FX_VELOCITY
out vec4 v_clip;
out vec4 v_prev_clip;
#endif

mat4 skin(int base) {
  return a_weights.x * u_joints[base + int(a_joints.x)] +
         a_weights.y * u_joints[base + int(a_joints.y)] +
         a_weights.z * u_joints[base + int(a_joints.z)] +
         a_weights.w * u_joints[base + int(a_joints.w)];
}

void main() {
  mat4 model = u_model;
  mat4 prev = u_prev_model;
  mat3 nmat = u_normal_matrix;
  if ((u_attribs & 16) != 0) {
    model = skin(u_joint_base);
    prev = skin(u_prev_joint_base);
    mat3 m = mat3(model);
    nmat = abs(determinant(m)) > 1e-20 ? transpose(inverse(m)) : m;  // no NaN from a 0 scale
  }
  vec4 world = model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = nmat * a_normal;
  v_tangent = vec4(mat3(model) * a_tangent.xyz, a_tangent.w);
  v_uv0 = a_uv0;
  v_uv1 = a_uv1;
  v_color = (u_attribs & 8) != 0 ? a_color : vec4(1.0);
  gl_Position = u_view_proj * world;
#ifdef FX_VELOCITY
  v_clip = gl_Position;
  v_prev_clip = u_prev_view_proj * (prev * vec4(a_position, 1.0));
#endif
}
)";

}  // namespace

std::string sceneVertexSource(const SceneShaderOptions& options) {
  std::string s = "#version 450 core\n";
  if (options.velocity) s += "#define FX_VELOCITY 1\n";
  return s + kVertex;
}

}  // namespace fx::gl
