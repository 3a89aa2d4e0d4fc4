# shader_path/: the GLSL paths (fragment and compute), their contexts, program build and timing.
# Depends on common/ only.

file(GLOB_RECURSE ISOTRACE_SHADER_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(isotrace_shader STATIC ${ISOTRACE_SHADER_SOURCES})
# glad is public: gl_check.h (used by the tests and the viewer) includes <glad/gl.h>.
# libOSMesa is not linked: osmesa_context.cpp opens it at run time (see there why); its header
# comes from the pkg-config include path.
target_include_directories(isotrace_shader PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(isotrace_shader
  PUBLIC isotrace_codegen glad
  PRIVATE OpenGL::EGL OpenGL::OpenGL glfw
          glslang::glslang glslang::glslang-default-resource-limits ${CMAKE_DL_LIBS})
