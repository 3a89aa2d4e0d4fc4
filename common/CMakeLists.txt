# common/: scene model, expression language, code generation, marching core, images, stats.
# Depends on nothing of ours. Each sub-folder is its own small library so that a part can be
# built and tested alone; isotrace_common is all of them together.

# isotrace_common_part(NAME DIRS dir... [LIBS ...]): a static library of the .cpp files in DIRS.
function(isotrace_common_part name)
  cmake_parse_arguments(P "" "" "DIRS;LIBS" ${ARGN})
  set(sources)
  foreach(dir ${P_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PUBLIC ${P_LIBS})
endfunction()

# toml++ is a shared library in the usual builds. The fuzz build compiles it from its headers
# instead, so that the sanitizers and its own assertions watch its parser too.
if(ISOTRACE_FUZZ)
  add_library(isotrace_toml INTERFACE)
  target_compile_definitions(isotrace_toml INTERFACE TOML_HEADER_ONLY=1)
else()
  add_library(isotrace_toml INTERFACE)
  target_link_libraries(isotrace_toml INTERFACE tomlplusplus::tomlplusplus)
endif()

# Text for messages (numbers, escaped bytes): below everything, since every error uses it.
isotrace_common_part(isotrace_text DIRS text)
# The SIGINT/SIGTERM clean-up of temporary files: below the writers that register them.
isotrace_common_part(isotrace_interrupt DIRS interrupt)
isotrace_common_part(isotrace_expr DIRS expr LIBS isotrace_text)
isotrace_common_part(isotrace_scene DIRS scene march LIBS isotrace_toml isotrace_text)
isotrace_common_part(isotrace_image DIRS image
  LIBS OpenEXR::OpenEXR PNG::PNG isotrace_text isotrace_interrupt)
isotrace_common_part(isotrace_stats DIRS stats LIBS isotrace_text)
isotrace_common_part(isotrace_common DIRS . cpu device diagnose
  LIBS isotrace_expr isotrace_scene isotrace_image isotrace_stats Threads::Threads)
isotrace_common_part(isotrace_interval DIRS interval LIBS isotrace_expr)
# Code generation: the program description of a plan and its GLSL and CUDA dialects, with the
# hand-written parts of the programs (common/march/glsl/*.glsl, common/march/cuda/*.cu) embedded
# as text by a build step (re-run when one changes; a new one is picked up by the glob).
file(GLOB ISOTRACE_PROGRAM_TEMPLATES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/march/glsl/*.glsl" "${CMAKE_CURRENT_SOURCE_DIR}/march/cuda/*.cu")
set(ISOTRACE_PROGRAM_TEMPLATES_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/program_templates.cpp")
add_custom_command(
  OUTPUT "${ISOTRACE_PROGRAM_TEMPLATES_CPP}"
  COMMAND "${CMAKE_COMMAND}" "-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/march"
          "-DOUTPUT=${ISOTRACE_PROGRAM_TEMPLATES_CPP}" "-DFILES=${ISOTRACE_PROGRAM_TEMPLATES}"
          "-DINCLUDE=common/codegen/templates.h" "-DNAMESPACE=isotrace::codegen"
          "-DFUNCTION=all_templates" "-DSOURCE_NOTE=common/march/glsl/*.glsl, common/march/cuda/*.cu"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_text_files.cmake"
  DEPENDS ${ISOTRACE_PROGRAM_TEMPLATES} "${CMAKE_CURRENT_SOURCE_DIR}/embed_text_files.cmake"
  COMMENT "Embedding the program templates of common/march/"
  VERBATIM)
isotrace_common_part(isotrace_codegen DIRS codegen LIBS isotrace_common)
target_sources(isotrace_codegen PRIVATE "${ISOTRACE_PROGRAM_TEMPLATES_CPP}")
# The certified reference path: interval arithmetic on the same SSA programs, in double.
isotrace_common_part(isotrace_reference DIRS reference LIBS isotrace_interval isotrace_common)
