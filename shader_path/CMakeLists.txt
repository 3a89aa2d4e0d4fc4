# shader_path/: the GLSL paths (fragment and compute), their contexts, program build and timing.
# Depends on common/ only.

# The marcher templates stay plain .glsl files; a build step embeds their bytes (re-run when
# one changes, a new one picked up by the glob).
file(GLOB ISOTRACE_GLSL_TEMPLATES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/templates/*.glsl")
set(ISOTRACE_GLSL_TEMPLATES_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/glsl_templates_data.cpp")
add_custom_command(
  OUTPUT "${ISOTRACE_GLSL_TEMPLATES_CPP}"
  COMMAND "${CMAKE_COMMAND}" "-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/templates"
          "-DOUTPUT=${ISOTRACE_GLSL_TEMPLATES_CPP}" "-DFILES=${ISOTRACE_GLSL_TEMPLATES}"
          "-DINCLUDE=shader_path/glsl_templates.h" "-DNAMESPACE=isotrace::glsl"
          "-DFUNCTION=all_templates" "-DSOURCE_NOTE=shader_path/templates/*.glsl"
          -P "${PROJECT_SOURCE_DIR}/common/embed_text_files.cmake"
  DEPENDS ${ISOTRACE_GLSL_TEMPLATES} "${PROJECT_SOURCE_DIR}/common/embed_text_files.cmake"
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
