# compare/: the harness as a library (diff, accuracy, statistics, reports) and the thin
# `isotrace` command line over it.
file(GLOB_RECURSE ISOTRACE_COMPARE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER ISOTRACE_COMPARE_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(isotrace_compare STATIC ${ISOTRACE_COMPARE_SOURCES})
target_link_libraries(isotrace_compare
  PUBLIC isotrace_common isotrace_reference isotrace_shader
  PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR PNG::PNG)
if(ISOTRACE_HAVE_CUDA)
  target_link_libraries(isotrace_compare PUBLIC isotrace_cuda)
endif()

add_executable(isotrace main.cpp)
target_link_libraries(isotrace PRIVATE isotrace_compare CLI11::CLI11)
target_compile_definitions(isotrace_compare PRIVATE ISOTRACE_VERSION="${PROJECT_VERSION}")
