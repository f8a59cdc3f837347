// The catalogue of error ids (docs/errors.md). Every kind of error the engine raises has one
// stable id here, so tests and tools can tell errors apart by id and location while the wording of
// the message stays free to improve. The list is an X-macro, the way sokol_gfx lists its log
// items (_SG_LOG_ITEMS): one line per id gives the enumerator, its name and its summary.
//
// Ids are named MODULE_WHAT in snake_case. An id names a rule, not a sentence: several messages
// may share one (every "X does not exist" of a glTF file is gltf_missing_object). Add new ids at
// the end of their group; the names are the stable part, the numeric values are not.
#pragma once

#include <string_view>

#include "engine/core/error.h"
#include "engine/core/error_ids.h"

// clang-format off
#define FX_ERROR_IDS(X) \
  X(generic, "an error raised without an id") \
  /* Files (engine/core, and every reader that opens one). */ \
  X(file_unreadable, "a file cannot be opened or read") \
  X(file_not_found, "a file named in a document does not exist") \
  X(file_too_large, "a file is above the size its reader accepts") \
  X(file_write_failed, "a file cannot be written or renamed into place") \
  /* JSON syntax and typed reads (engine/core/json*). */ \
  X(json_syntax, "the text is not valid JSON") \
  X(json_number_range, "a number does not fit in a double") \
  X(json_too_deep, "objects and arrays are nested too deeply") \
  X(json_duplicate_key, "an object has the same key twice") \
  X(json_type, "a value has the wrong JSON type or shape") \
  X(json_unknown_key, "an object has a key its reader does not know") \
  X(json_missing_key, "an object lacks a required key") \
  X(json_unknown_choice, "a string is not one of the allowed choices") \
  X(json_out_of_range, "a number is outside its allowed range") \
  /* Sizes, as read from graph and effect files (engine/graph/size_read.cpp) and resolved. */ \
  X(size_mixed, "a size mixes a scale with width and height") \
  X(size_missing, "a size gives neither a scale nor width and height") \
  X(size_scale_arity, "a size's scale array does not have two values") \
  X(size_scale_not_positive, "a scale is 0 or negative") \
  X(size_side_zero, "an absolute size has a side below 1") \
  X(size_relative_unknown, "a size is relative to a resource that does not exist") \
  X(size_too_large, "a size resolves above the texture limit") \
  X(size_cycle, "relative sizes form a cycle") \
  /* Graph files (engine/graph/graph_file*.cpp). */ \
  X(graph_empty_name, "a pass or resource has an empty name") \
  X(graph_unknown_resource, "a graph file names a resource that is neither declared nor imported") \
  X(graph_duplicate_import, "a graph file imports a resource twice") \
  X(graph_unknown_import, "an import is neither a standard import nor declared") \
  X(graph_duplicate_output, "a graph file lists an output twice") \
  /* Graph checks of the compiler (engine/graph/compile_*.cpp). */ \
  X(graph_viewport_range, "the viewport is outside the texture limits") \
  X(graph_duplicate_resource, "a resource is declared twice") \
  X(graph_unknown_format, "a resource has a format the compiler does not know") \
  X(graph_history_imported, "a resource is both imported and history") \
  X(graph_undeclared_resource, "a pass reads or writes a resource that is not declared") \
  X(graph_listed_twice, "a pass lists one resource twice in its reads or writes") \
  X(graph_duplicate_pass, "two passes have the same name") \
  X(graph_no_writes, "a pass writes nothing and has no side effect") \
  X(graph_two_writers, "a resource is written by two passes") \
  X(graph_self_dependency, "a pass reads and writes one resource that is not history") \
  X(graph_unwritten_read, "a pass reads a resource that no pass writes") \
  X(graph_history_no_writer, "a history resource has no writer") \
  X(graph_unknown_output, "an output is not a declared resource") \
  X(graph_output_never_written, "an output is never written") \
  X(graph_cycle, "passes depend on each other in a cycle") \
  /* Frame graph II: versions and plan explanations (engine/graph, issue 14). */ \
  X(graph_modify_history, "a pass modifies a history resource") \
  X(graph_modify_unwritten, "a pass modifies a resource that no pass writes and that is not imported") \
  X(graph_why_unknown, "plan --why names neither a pass nor a resource of the plan") \
  X(graph_subresource_none, "a name addresses a mip level or array layer of a texture that declares none") \
  X(graph_subresource_index, "a mip level or array layer index is outside the texture's declared count") \
  X(graph_subresource_mixed, "a texture is written whole by one pass and per level or layer by another") \
  X(graph_subresource_count, "a texture declares more mip levels than its size has, or a count out of range") \
  X(graph_subresource_kind, "an imported, history or mipmapped resource declares levels or layers") \
  /* Effect files (engine/effect/effect_file.cpp, effect_check.cpp). */ \
  X(effect_unknown, "a chain names an effect the library does not have") \
  X(effect_name_mismatch, "an effect's name differs from its folder") \
  X(effect_no_passes, "an effect has no passes") \
  X(effect_texture_source, "a texture has not exactly one of 'file' and 'param'") \
  X(effect_texture_param, "a texture names a parameter that is not a file parameter") \
  X(effect_footprint, "an effect's footprint is malformed") \
  X(effect_footprint_param, "a footprint names a parameter that is not a float or int") \
  X(effect_computed_param, "a computed uniform names a parameter that is not a float") \
  X(effect_unknown_scene_buffer, "an input names a scene buffer that does not exist") \
  X(effect_malformed_ref, "an input reference is malformed or empty") \
  X(effect_bad_index, "an input's index expression does not parse") \
  X(effect_duplicate_output, "two passes of an effect write one output") \
  X(effect_duplicate_pass, "two passes of an effect have one name") \
  X(effect_plain_name, "a pass or output name has a character other than [A-Za-z0-9_-]") \
  X(effect_glsl_name, "a name cannot be declared in GLSL") \
  X(effect_glsl_clash, "two names of an effect have the same GLSL name") \
  X(effect_repeat_param, "a pass repeat is neither a count nor an int parameter") \
  X(effect_repeat_too_many, "a pass repeats more times than allowed") \
  X(effect_repeat_zero, "an effect's last pass repeats zero times") \
  X(effect_unknown_texture, "an input names a texture the effect does not declare") \
  X(effect_unknown_input, "an input names an output no pass of the effect writes") \
  X(effect_later_pass, "an input reads the output of a later pass") \
  X(effect_self_read, "a pass reads its own output") \
  X(effect_repeated_no_index, "an input reads a repeated output without an index") \
  X(effect_not_repeated_index, "an input indexes an output that is not repeated") \
  X(effect_index_out_of_range, "an index evaluates outside its repeated pass and has no fallback") \
  X(effect_index_forward, "a repeated pass reads a later instance of itself") \
  X(effect_size_of_unknown, "a relative size names a sampler that is not an input of the pass") \
  X(effect_size_of_texture, "a relative size names a texture sampler") \
  X(effect_tile_input, "a tiled pass names a sampler that is not one of its inputs") \
  X(effect_tile_param, "a tile radius names a parameter that is not a float or int") \
  X(effect_level_malformed, "a pass's level is not TEXTURE.mip[EXPR] or TEXTURE.layer[EXPR] with a plain texture name") \
  X(effect_level_clash, "a texture of levels or layers has the name of a pass output") \
  X(effect_level_use, "a level or layer is the effect's result, or is read as history or with mipmap filtering") \
  X(effect_level_format, "the passes that write the levels or layers of one texture differ in format") \
  X(effect_level_index, "a level index is out of range, written twice, or leaves a level unwritten") \
  X(effect_level_size, "a level's size is not half the level above it at every viewport size") \
  X(effect_level_layer_mip, "a pass's level names both a layer and a mip level (TEXTURE.layer[E].mip[E])") \
  X(effect_level_mixed, "one texture of an effect is written both as mip levels and as array layers") \
  X(effect_layer_index, "a layer index is out of range, written twice, or leaves a layer unwritten") \
  X(effect_layer_size, "a layer's size is not that of layer 0 at every viewport size") \
  /* Parameters (engine/effect/params.cpp). */ \
  X(param_unknown, "a chain sets a parameter its effect does not have") \
  X(param_empty_path, "a file parameter is an empty path") \
  X(param_enum_choices, "an enum has no choices, or a parameter that is not an enum has some") \
  X(param_bound_not_numeric, "a non-numeric parameter has 'min' or 'max'") \
  X(param_min_above_max, "a parameter's 'min' is above its 'max'") \
  X(param_default_out_of_range, "a parameter's default is outside [min, max]") \
  /* Chain files (engine/effect/chain_file.cpp, chain_mask.cpp). */ \
  X(chain_bad_vector, "a position is not three finite numbers") \
  X(chain_area_size, "an area's size is not positive and finite") \
  X(chain_effect_path, "an entry names an effect by path instead of by name") \
  X(chain_mask_and_area, "an entry has both a mask and an area") \
  X(chain_instance_name, "an instance name has a reserved character") \
  X(mask_unnamed, "a mask has no name") \
  X(mask_no_polygons, "a mask has no polygons") \
  X(mask_bad_polygon, "a mask polygon is not simple or has no area") \
  X(mask_too_many, "a chain uses more masks than the stencil holds") \
  X(mask_unknown, "an entry names a mask neither the chain nor the scene declares") \
  /* .cube LUT files (engine/effect/cube_lut*.cpp). */ \
  X(lut_syntax, "a .cube line is neither a keyword nor table data, or a string is unterminated") \
  X(lut_bad_value, "a .cube keyword has a wrong or malformed value") \
  X(lut_keyword_order, "a .cube keyword comes after the table, or the table before LUT_3D_SIZE") \
  X(lut_duplicate_keyword, "a .cube keyword appears twice") \
  X(lut_unknown_keyword, "a .cube keyword is unknown") \
  X(lut_unsupported, "a .cube file is a 1D LUT") \
  X(lut_missing_size, "a .cube file has no LUT_3D_SIZE") \
  X(lut_domain, "a .cube domain is empty or inverted") \
  X(lut_table_size, "a .cube table has the wrong number of lines or values on a line") \
  /* GLSL sources and programs (engine/effect/glsl_source.cpp, engine/gl/shader.cpp). */ \
  X(glsl_include_cycle, "#include files include each other in a cycle") \
  X(glsl_include_missing, "an #include names a file that cannot be read") \
  X(glsl_include_syntax, "an #include line is malformed") \
  X(glsl_version_line, "a shader has its own #version line") \
  X(glsl_compile, "the GLSL compiler rejects a shader") \
  X(glsl_link, "the GLSL linker rejects a program") \
  /* GLSL limits and authoring messages (authoring: engine/effect/glsl_source.cpp, engine/gl/exec_compile.cpp). */ \
  X(glsl_include_too_deep, "#include files nest deeper than the include depth limit") \
  X(glsl_expanded_too_large, "a shader with its #include files expanded is above the size limit") \
  X(glsl_file_too_large, "a GLSL file is above the size limit") \
  X(glsl_not_a_file, "a shader or #include path names something other than a regular file") \
  X(glsl_path_outside, "a shader or #include path leaves the effect's search folder and the chain's folder") \
  X(glsl_line_directive, "a shader has its own #line directive") \
  X(glsl_no_effect, "a shader does not define vec4 effect(vec2 uv, ivec2 pixel)") \
  X(glsl_compute_only, "a shader compiles as a fragment shader but not as a compute shader") \
  /* Running a plan on the GPU (engine/gl). */ \
  X(exec_pass_no_program, "a pass of the plan has no program") \
  X(exec_scene_pass_no_color, "a scene pass does not write scene.color") \
  X(exec_mask_pass_no_mask, "a mask pass draws no mask") \
  X(exec_mask_pass_shape, "a mask pass does not read scene.depth and write one stencil") \
  X(exec_masks_need_scene, "the masks of a chain need a scene and there is none") \
  X(exec_area_needs_scene, "an area needs a scene and there is none") \
  X(exec_scene_buffer_needs_scene, "a pass reads scene.depth, scene.velocity or scene.normal and there is no scene") \
  X(exec_no_input, "a chain has neither a scene nor an input image") \
  X(exec_unknown_resource, "a read-back names a resource the plan lacks or did not allocate") \
  X(exec_out_of_memory, "the GL driver cannot allocate a texture the plan needs") \
  X(texture_load_failed, "an effect's texture cannot be loaded") \
  X(image_decode_failed, "an image file cannot be decoded") \
  X(gpu_upload_failed, "uploading data to the GPU failed") \
  X(gpu_framebuffer_incomplete, "a framebuffer the scene pass needs is incomplete or has no target") \
  X(gl_context_unavailable, "no OpenGL 4.5 core context or window can be created") \
  X(scene_camera_missing, "a camera index names no camera of the scene") \
  X(expand_link_internal, "expansion made a program without its graph pass or output (a bug)") \
  /* Reliability: limits and hostile input (engine/core/limits.h, docs/reliability.md). */ \
  X(file_not_regular, "a file is a FIFO, device, socket or other file that is not regular") \
  X(path_too_long, "a path is longer than the path limit") \
  X(path_component_too_long, "a name between slashes of a path is longer than the limit") \
  X(json_nul_byte, "a JSON text contains a NUL byte") \
  X(json_too_large, "a JSON text is larger than the limit") \
  X(image_too_large, "an image's header claims a size above the image limits") \
  X(lut_too_large, "a .cube file's LUT_3D_SIZE is above the limit") \
  X(lut_not_cube, "a file given as a LUT is not a .cube file") \
  X(effect_index_too_deep, "an index expression nests deeper than the limit") \
  X(effect_too_many_passes, "an effect has more passes than the limit") \
  X(chain_too_many_entries, "a chain has more effects than the limit") \
  X(mask_too_many_points, "a mask polygon has more points than the limit") \
  X(mask_not_planar, "a mask polygon's points do not lie in one plane") \
  X(mask_too_complex, "a mask polygon takes more work to triangulate than the limit") \
  X(gltf_index_invalid, "a glTF index or count is negative, not an integer, or above int32") \
  X(gltf_accessor_budget, "a glTF file's accessors claim more numbers than the loader's budget") \
  X(gltf_min_version, "a glTF asset's minVersion is above the 2.0 this loader implements") \
  /* Speed-against-error specs (tools/fxgraph/frontier_spec.cpp, docs/speed-vs-error.md). */ \
  X(frontier_no_settings, "a frontier spec lists no settings") \
  X(frontier_duplicate_label, "two settings of a frontier spec share a label") \
  X(frontier_unknown_setting, "a frontier spec's reference or default names no setting") \
  X(frontier_unknown_entry, "a setting's params name no entry of the chain") \
  X(frontier_reference_size, "a reference image's size differs from the size rendered") \
  /* glTF files (engine/scene/gltf*.cpp). */ \
  X(gltf_glb_invalid, "a GLB container is truncated or malformed") \
  X(gltf_version, "a glTF asset's version is not 2.x") \
  X(gltf_extension_unsupported, "a glTF file requires an extension the loader does not support") \
  X(gltf_uri_invalid, "a glTF uri is malformed or points outside the asset's folder") \
  X(gltf_data_uri_invalid, "a glTF data URI is malformed or its length is wrong") \
  X(gltf_too_many_entries, "a glTF array has more entries than the loader accepts") \
  X(gltf_buffer_no_uri, "a buffer other than a GLB's first has no uri") \
  X(gltf_view_past_buffer, "a bufferView ends past the end of its buffer") \
  X(gltf_image_no_source, "an image has neither a uri nor a bufferView") \
  X(gltf_missing_object, "a glTF index names an object that does not exist") \
  X(gltf_accessor_invalid, "an accessor's type, count, stride, sparse data or values are invalid") \
  X(gltf_accessor_bounds, "an accessor reads past the end of its bufferView") \
  X(gltf_limit, "a glTF file is above one of the loader's limits") \
  X(gltf_image_invalid, "an image cannot be decoded or loaded") \
  X(gltf_material_invalid, "a material, texture or sampler has an invalid value") \
  X(gltf_mesh_invalid, "a mesh primitive is invalid") \
  X(gltf_node_invalid, "a node's transform or hierarchy is invalid") \
  X(gltf_camera_invalid, "a camera's projection is invalid") \
  X(gltf_light_invalid, "a light's type or values are invalid") \
  X(gltf_skin_invalid, "a skin's joints or matrices are invalid") \
  X(gltf_animation_invalid, "an animation's samplers or channels are invalid") \
  X(gltf_load_failed, "the glTF loader failed for another reason")
// clang-format on

namespace fx {

enum class ErrorId : uint16_t {
#define FX_ERROR_ID_ENUM(name, summary) name,
  FX_ERROR_IDS(FX_ERROR_ID_ENUM)
#undef FX_ERROR_ID_ENUM
};

#define FX_ERROR_ID_COUNT(name, summary) +1
inline constexpr int kErrorIdCount = 0 FX_ERROR_IDS(FX_ERROR_ID_COUNT);
#undef FX_ERROR_ID_COUNT

// The id's name as written in the catalogue ("json_syntax"); "" for a value outside it.
[[nodiscard]] std::string_view errorIdName(ErrorId id);
// The catalogue's one-line summary of the id; "" for a value outside it.
[[nodiscard]] std::string_view errorIdSummary(ErrorId id);

}  // namespace fx
