# engine/core: errors, JSON with locations, logging, image I/O.
fx_module(fx_core engine/core)
target_link_libraries(fx_core PUBLIC nlohmann_json::nlohmann_json)
# stb: headers only (no -lstb); stb_impl.cpp compiles the implementations in, warnings off.
target_include_directories(fx_core SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::STB,INTERFACE_INCLUDE_DIRECTORIES>)
# It defines the stb implementation macros before its includes: no precompiled header first,
# and no other file before it in a unity build.
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/core/stb_impl.cpp PROPERTIES
  COMPILE_OPTIONS -w SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
# Under the sanitizers (cmake/reliability.cmake): stb_image copies a zero-length IDAT chunk with
# memcpy(NULL, p, 0), undefined by the letter of the C standard and harmless in practice
# (fuzz_image found it, docs/reliability.md). That one check is off for stb's code alone.
if(FXGRAPH_SANITIZE OR FXGRAPH_FUZZ)
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/engine/core/stb_impl.cpp APPEND PROPERTY
    COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()

# engine/graph: the frame-graph compiler. Pure C++: it must never link GL.
fx_module(fx_graph engine/graph STD_PCH)
target_link_libraries(fx_graph PUBLIC fx_core)

# engine/effect: effect and chain files, GLSL preprocessing, chain-to-graph expansion. No GL.
fx_module(fx_effect engine/effect)
target_link_libraries(fx_effect PUBLIC fx_graph fx_core)
target_compile_definitions(fx_effect PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# engine/gl: the only module that calls OpenGL.
fx_module(fx_gl engine/gl)
target_link_libraries(fx_gl PUBLIC fx_core fx_graph fx_effect fx_glad)

# engine/gl/window: the GLFW context, for the viewer only.
if(FXGRAPH_VIEWER)
  fx_module(fx_gl_window engine/gl/window)
  target_link_libraries(fx_gl_window PUBLIC fx_gl glfw)
endif()

# engine/scene: glTF 2.0 into a plain scene model; animation and skinning on the CPU. No GL.
fx_module(fx_scene engine/scene <tiny_gltf.h>)
target_link_libraries(fx_scene PUBLIC fx_core TinyGLTF::TinyGLTF glm::glm)

# engine/gl/scene: the glTF scene on the GPU (the plan's scene pass). Its own module so fx_gl
# (the executor) stays free of the scene model and tinygltf.
fx_module(fx_gl_scene engine/gl/scene)
target_link_libraries(fx_gl_scene PUBLIC fx_gl fx_scene)
