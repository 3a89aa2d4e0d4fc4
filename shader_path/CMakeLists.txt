# shader_path/: the GLSL paths (fragment and compute), their contexts, program build and timing.
# Depends on common/ only.
file(GLOB_RECURSE ISOTRACE_SHADER_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(isotrace_shader STATIC ${ISOTRACE_SHADER_SOURCES})
target_link_libraries(isotrace_shader
  PUBLIC isotrace_common
  PRIVATE glad OpenGL::EGL OpenGL::OpenGL PkgConfig::OSMESA glfw
          glslang::glslang glslang::glslang-default-resource-limits ${CMAKE_DL_LIBS})
