# Generate glad2's GL 4.5 core + EGL 1.5 loader at build time with Debian's `glad` (python3-glad).
# --reproducible makes glad use the specifications it ships instead of downloading them.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(GLAD_EXTENSIONS
    EGL_EXT_platform_base,EGL_EXT_platform_device,EGL_EXT_device_base,EGL_EXT_device_enumeration,EGL_EXT_device_query,EGL_MESA_platform_surfaceless,EGL_KHR_surfaceless_context,EGL_KHR_create_context,EGL_KHR_no_config_context,GL_KHR_debug)
set(GLAD_OUTPUTS ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/src/egl.c ${GLAD_DIR}/include/glad/gl.h
                 ${GLAD_DIR}/include/glad/egl.h)
add_custom_command(
  OUTPUT ${GLAD_OUTPUTS}
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5,egl=1.5
          --extensions ${GLAD_EXTENSIONS} --out-path ${GLAD_DIR} c --loader
  COMMENT "Generating the glad GL/EGL loader"
  VERBATIM)
add_library(fx_glad STATIC ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/src/egl.c)
target_include_directories(fx_glad SYSTEM PUBLIC ${GLAD_DIR}/include)
target_link_libraries(fx_glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(fx_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
