# The viewer. Logic that needs no window (chain edits, parameter widgets, timing, arguments, the
# reload target and the scene-buffer display on a headless context) is its own library so
# tests/viewer runs it without a display; the rest draws with ImGui.
set(FX_VIEWER_LOGIC buffer_view.cpp chain_model.cpp chain_locations.cpp entry_costs.cpp
                    orbit_camera.cpp param_widgets.cpp timing_history.cpp viewer_args.cpp
                    viewer_apply.cpp)
list(TRANSFORM FX_VIEWER_LOGIC PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(fx_viewer_logic STATIC ${FX_VIEWER_LOGIC})
target_include_directories(fx_viewer_logic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fx_viewer_logic PUBLIC fx_effect fx_scene fx_gl_scene PRIVATE fx_warnings)
fx_precompile(fx_viewer_logic)

file(GLOB FX_VIEWER_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FX_VIEWER_SRCS ${FX_VIEWER_LOGIC})
add_executable(fxgraph-viewer ${FX_VIEWER_SRCS})
fx_precompile(fxgraph-viewer)
target_include_directories(fxgraph-viewer PRIVATE ${PROJECT_SOURCE_DIR})
# Debian's libimgui.a carries the GLFW and OpenGL3 backends; their headers are in backends/.
target_include_directories(fxgraph-viewer SYSTEM PRIVATE /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(fxgraph-viewer PRIVATE fx_viewer_logic fx_gl_scene fx_gl_window
                                             PkgConfig::IMGUI glfw fx_warnings)
