# shader_path/: the GLSL paths (fragment and compute), their contexts, program build and timing.
# Depends on common/ only.

# The marcher templates stay plain .glsl files; a build step embeds their bytes (re-run when
# one changes, a new one picked up by the glob).
file(GLOB ISOTRACE_GLSL_TEMPLATES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/templates/*.glsl")
set(ISOTRACE_GLSL_TEMPLATES_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/glsl_templates_data.cpp")
add_custom_command(
  OUTPUT "${ISOTRACE_GLSL_TEMPLATES_CPP}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${ISOTRACE_GLSL_TEMPLATES_CPP}"
          "-DTEMPLATES=${ISOTRACE_GLSL_TEMPLATES}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake"
  DEPENDS ${ISOTRACE_GLSL_TEMPLATES} "${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake"
  COMMENT "Embedding shader_path/templates/*.glsl"
  VERBATIM)

file(GLOB_RECURSE ISOTRACE_SHADER_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(isotrace_shader STATIC ${ISOTRACE_SHADER_SOURCES} "${ISOTRACE_GLSL_TEMPLATES_CPP}")
# glad is public: gl_check.h (used by the tests and, later, the viewer) includes <glad/gl.h>.
# libOSMesa is not linked: osmesa_context.cpp opens it at run time (see there why); its header
# comes from the pkg-config include path.
target_include_directories(isotrace_shader PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(isotrace_shader
  PUBLIC isotrace_common glad
  PRIVATE OpenGL::EGL OpenGL::OpenGL glfw
          glslang::glslang glslang::glslang-default-resource-limits ${CMAKE_DL_LIBS})
