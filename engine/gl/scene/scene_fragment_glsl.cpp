// The scene fragment shader: glTF metallic-roughness with the BRDF of scene_brdf_glsl.cpp
// (docs/shading.md), punctual lights, a constant ambient term, emission, alpha modes; optional
// velocity and normal outputs.
#include "engine/gl/scene/scene_shaders.h"

namespace fx::gl {
namespace {

const char* kFragment = R"(
// The draw's material, a range of one uniform buffer (std140). Uniform data, not an SSBO: helper
// invocations must read it too, for the UVs whose derivatives pick mip levels, and llvmpipe
// skips buffer loads in helper invocations.
layout(std140, binding = 0) uniform Material {
  vec4 base_color;
  vec4 emissive;       // rgb: factor x strength; a: alpha cutoff
  vec4 pbr;            // metallic, roughness, normal scale, occlusion strength
  ivec4 uv_set;        // base, metallic-roughness, normal, occlusion: UV set, -1 none
  ivec4 flags;         // emissive UV set, alpha mode (0 opaque, 1 mask, 2 blend), double-sided
  vec4 uv_transform[10];
} u_mat;

struct Light {
  vec4 position_type;    // xyz world position; w: 0 directional, 1 point, 2 spot
  vec4 direction_range;  // xyz: the direction it shines (unit); w: range, 0 infinite
  vec4 color;            // rgb: colour x intensity (lux or candela)
  vec4 cone;             // spot: x angle scale, y angle offset (KHR_lights_punctual)
};
layout(std430, binding = 2) readonly buffer Lights { Light u_lights[]; };

layout(binding = 0) uniform sampler2D t_base_color;
layout(binding = 1) uniform sampler2D t_metallic_roughness;
layout(binding = 2) uniform sampler2D t_normal;
layout(binding = 3) uniform sampler2D t_occlusion;
layout(binding = 4) uniform sampler2D t_emissive;

uniform int u_attribs;
uniform int u_light_count;
uniform vec3 u_ambient;     // constant ambient radiance
uniform vec4 u_camera;      // perspective: (position, 1); orthographic: (towards the viewer, 0)
uniform vec2 u_resolution;  // target size in pixels

in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv0;
in vec2 v_uv1;
in vec4 v_color;
#ifdef FX_VELOCITY
in vec4 v_clip;
in vec4 v_prev_clip;
layout(location = FX_VELOCITY) out vec2 o_velocity;
#endif
#ifdef FX_NORMAL_OUT
layout(location = FX_NORMAL_OUT) out vec4 o_normal;
#endif
layout(location = 0) out vec4 o_color;

vec2 materialUv(int slot, int set) {
  vec3 uv = vec3(set == 1 ? v_uv1 : v_uv0, 1.0);
  return vec2(dot(u_mat.uv_transform[2 * slot].xyz, uv),
              dot(u_mat.uv_transform[2 * slot + 1].xyz, uv));
}

vec3 shadeLight(Light light, vec3 N, vec3 V, vec3 diffuse, vec3 f0, float a) {
  vec3 L;
  float attenuation = 1.0;
  int type = int(light.position_type.w);
  if (type == 0) {
    L = -light.direction_range.xyz;
  } else {
    vec3 d = light.position_type.xyz - v_world;
    float dist2 = max(dot(d, d), 1e-8);
    L = d * inversesqrt(dist2);
    attenuation = 1.0 / dist2;
    float range = light.direction_range.w;
    if (range > 0.0) {
      float q = dist2 / (range * range);
      attenuation *= clamp(1.0 - q * q, 0.0, 1.0);  // glTF: 1 - (d / range)^4
    }
    if (type == 2) {
      float cd = dot(light.direction_range.xyz, -L);
      float s = clamp(cd * light.cone.x + light.cone.y, 0.0, 1.0);
      attenuation *= s * s;
    }
  }
  if (!(attenuation > 0.0)) return vec3(0.0);
  return fx_brdf(N, V, L, diffuse, f0, a) * light.color.rgb * attenuation;
}

// The shading normal: the interpolated normal perturbed by the tangent-space normal map
// (`texel`, sampled at `uv`), and negated on back faces (only double-sided materials draw those),
// as glTF's sample viewer does. `duv` and `dp` are the screen derivatives of uv and v_world.
vec3 shadingNormal(bool mapped, vec3 texel, float normalScale, vec4 duv, mat2x3 dp) {
  float side = gl_FrontFacing ? 1.0 : -1.0;
  vec3 ng = dot(v_normal, v_normal) > 0.0 ? normalize(v_normal) : vec3(0.0, 0.0, 1.0);
  if (!mapped) return side * ng;
  vec3 t, b;
  if ((u_attribs & 1) != 0 && dot(v_tangent.xyz, v_tangent.xyz) > 0.0) {
    t = normalize(v_tangent.xyz - ng * dot(ng, v_tangent.xyz));
    b = cross(ng, t) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
  } else {  // no tangents: a cotangent frame from screen derivatives (Schueler 2013)
    vec3 dp2perp = cross(dp[1], ng), dp1perp = cross(ng, dp[0]);
    t = dp2perp * duv.x + dp1perp * duv.z;
    b = dp2perp * duv.y + dp1perp * duv.w;
    float m = max(dot(t, t), dot(b, b));
    if (m <= 0.0) return side * ng;
    t *= inversesqrt(m);
    b *= inversesqrt(m);
  }
  vec3 tn = texel * 2.0 - 1.0;
  tn.xy *= normalScale;
  vec3 n = mat3(t, b, ng) * tn;
  return side * (dot(n, n) > 0.0 ? normalize(n) : ng);
}

void main() {
  ivec4 uvSet = u_mat.uv_set;
  ivec4 flags = u_mat.flags;
  vec4 pbr = u_mat.pbr;
  // Every texture is sampled here, in uniform control flow and before any discard: implicit
  // derivatives (the mip level) are undefined in non-uniform branches, and llvmpipe then picks
  // wrong levels along triangle edges. A slot without a texture samples unit texture 0, which
  // GL defines as (0, 0, 0, 1), and its value is not used.
  vec2 normalUv = materialUv(2, max(uvSet.z, 0));
  vec4 baseTex = texture(t_base_color, materialUv(0, max(uvSet.x, 0)));
  vec4 mrTex = texture(t_metallic_roughness, materialUv(1, max(uvSet.y, 0)));
  vec3 normalTex = texture(t_normal, normalUv).xyz;
  float occlusionTex = texture(t_occlusion, materialUv(3, max(uvSet.w, 0))).r;
  vec3 emissiveTex = texture(t_emissive, materialUv(4, max(flags.x, 0))).rgb;
  vec4 duv = vec4(dFdx(normalUv), dFdy(normalUv));
  mat2x3 dp = mat2x3(dFdx(v_world), dFdy(v_world));

  vec4 base = u_mat.base_color * v_color;
  if (uvSet.x >= 0) base *= baseTex;
  if (flags.y == 1 && base.a < u_mat.emissive.a) discard;

  float metallic = pbr.x, roughness = pbr.y;
  if (uvSet.y >= 0) {
    roughness *= mrTex.g;
    metallic *= mrTex.b;
  }
  metallic = clamp(metallic, 0.0, 1.0);
  roughness = clamp(roughness, 0.03, 1.0);  // as fx_alpha has it, for the ambient term too
  float a = fx_alpha(roughness);

  vec3 N = shadingNormal(uvSet.z >= 0, normalTex, pbr.z, duv, dp);
  vec3 V = u_camera.w > 0.5 ? normalize(u_camera.xyz - v_world) : u_camera.xyz;
  vec3 diffuse = base.rgb * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);

  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) color += shadeLight(u_lights[i], N, V, diffuse, f0, a);
  float ao = 1.0;
  if (uvSet.w >= 0) ao = 1.0 + pbr.w * (occlusionTex - 1.0);
  float NdotV = max(dot(N, V), 1e-4);
  color += u_ambient * (diffuse + environmentBrdf(f0, roughness, NdotV)) * ao;
  vec3 emissive = u_mat.emissive.rgb;
  if (flags.x >= 0) emissive *= emissiveTex;
  color += emissive;
  // Keep within fp16: an overflow to Inf would poison every later blur.
  o_color = vec4(min(color, vec3(65504.0)), flags.y == 2 ? base.a : 1.0);
#ifdef FX_VELOCITY
  // Pixels per frame, +x right, +y up: where this surface moved since the previous frame.
  vec2 now = v_clip.xy / v_clip.w;
  vec2 before = v_prev_clip.w > 1e-6 ? v_prev_clip.xy / v_prev_clip.w : now;
  o_velocity = (now - before) * 0.5 * u_resolution;
#endif
#ifdef FX_NORMAL_OUT
  o_normal = vec4(N, 1.0);
#endif
}
)";

}  // namespace

std::string sceneFragmentSource(const SceneShaderOptions& options) {
  std::string s = "#version 450 core\n";
  if (options.velocity)
    s += "#define FX_VELOCITY " + std::to_string(options.velocityLocation()) + "\n";
  if (options.normal)
    s += "#define FX_NORMAL_OUT " + std::to_string(options.normalLocation()) + "\n";
  return s + sceneBrdfSource() + kFragment;
}

}  // namespace fx::gl
