// View distance of a window depth. TEMPORARY until effects/common/camera.glsl lands: then this
// file becomes fx_linear_depth from it.
#ifndef FX_DOF_DEPTH_GLSL
#define FX_DOF_DEPTH_GLSL
float dof_linear_depth(float d) { return fx_near * fx_far / (fx_far - d * (fx_far - fx_near)); }
#endif
