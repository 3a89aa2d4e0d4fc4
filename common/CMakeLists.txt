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
  if(NOT sources)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE "${PROJECT_SOURCE_DIR}")
    target_link_libraries(${name} INTERFACE ${P_LIBS})
    return()
  endif()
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

isotrace_common_part(isotrace_expr DIRS expr codegen)
isotrace_common_part(isotrace_scene DIRS scene march LIBS isotrace_toml)
isotrace_common_part(isotrace_image DIRS image LIBS OpenEXR::OpenEXR PNG::PNG)
isotrace_common_part(isotrace_stats DIRS stats)
isotrace_common_part(isotrace_common DIRS . cpu
  LIBS isotrace_expr isotrace_scene isotrace_image isotrace_stats Threads::Threads)
isotrace_common_part(isotrace_interval DIRS interval LIBS isotrace_expr)
# The certified reference path: interval arithmetic on the same SSA programs, in double.
isotrace_common_part(isotrace_reference DIRS reference LIBS isotrace_interval isotrace_common)
