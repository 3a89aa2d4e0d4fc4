# compare/: the harness as a library (diff, accuracy, statistics, reports) and the thin
# `isotrace` command line over it.
file(GLOB_RECURSE ISOTRACE_COMPARE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER ISOTRACE_COMPARE_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
list(FILTER ISOTRACE_COMPARE_SOURCES EXCLUDE REGEX ".*/viewer/.*")  # its own library, below
add_library(isotrace_compare STATIC ${ISOTRACE_COMPARE_SOURCES})
target_link_libraries(isotrace_compare
  PUBLIC isotrace_common isotrace_reference isotrace_shader
  PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR PNG::PNG)
if(ISOTRACE_HAVE_CUDA)
  target_link_libraries(isotrace_compare PUBLIC isotrace_cuda)
endif()

# The viewer (compare/viewer/, `isotrace view`): a library of its own, so that the harness and
# its tests need no window system or ImGui. Without ImGui the command says so instead.
if(TARGET PkgConfig::IMGUI)
  file(GLOB ISOTRACE_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp")
else()
  set(ISOTRACE_VIEWER_SOURCES viewer/view_cli.cpp viewer/no_imgui/run_view_unavailable.cpp)
endif()
add_library(isotrace_viewer STATIC ${ISOTRACE_VIEWER_SOURCES})
target_link_libraries(isotrace_viewer PUBLIC isotrace_compare PRIVATE CLI11::CLI11 glm::glm)
if(TARGET PkgConfig::IMGUI)
  target_link_libraries(isotrace_viewer PRIVATE PkgConfig::IMGUI glfw)
endif()

add_executable(isotrace main.cpp)
target_link_libraries(isotrace PRIVATE isotrace_compare isotrace_viewer CLI11::CLI11)
target_compile_definitions(isotrace_compare PRIVATE ISOTRACE_VERSION="${PROJECT_VERSION}")
