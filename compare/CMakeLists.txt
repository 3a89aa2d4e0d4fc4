# compare/: the harness, the reports, the path table, the command line and the viewer, each a
# library of its own so that a part links only what it needs (docs/design.md "Layout"):
#
#   harness/  diffs, accuracy against the reference, statistics, comparison and bench runs.
#             No GL, no CUDA: it runs whatever paths its PathRegistry gives it.
#   report/   report.md, report.json, CSV, SVG figures, heatmaps: files from harness results.
#   paths/    the path table's probes and factories: the one place that links GL and CUDA.
#   cli/      `isotrace`: one function per subcommand, flags declared once.
#   viewer/   `isotrace view`: the side-by-side window.

function(isotrace_compare_part name dir)
  cmake_parse_arguments(P "" "" "LIBS;PRIVATE_LIBS;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  foreach(pattern ${P_EXCLUDE})
    list(FILTER sources EXCLUDE REGEX "${pattern}")
  endforeach()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC ${P_LIBS} PRIVATE ${P_PRIVATE_LIBS})
endfunction()

isotrace_compare_part(isotrace_harness harness LIBS isotrace_codegen isotrace_reference)
isotrace_compare_part(isotrace_report report
  LIBS isotrace_harness PRIVATE_LIBS nlohmann_json::nlohmann_json OpenEXR::OpenEXR PNG::PNG)
target_compile_definitions(isotrace_report PRIVATE ISOTRACE_VERSION="${PROJECT_VERSION}")

isotrace_compare_part(isotrace_paths paths LIBS isotrace_harness isotrace_shader)
if(ISOTRACE_HAVE_CUDA)
  target_link_libraries(isotrace_paths PUBLIC isotrace_cuda)
endif()

# The viewer: a library of its own, so that the harness and its tests need no window system or
# ImGui. Without ImGui the command says so instead.
if(TARGET PkgConfig::IMGUI)
  file(GLOB ISOTRACE_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp")
else()
  set(ISOTRACE_VIEWER_SOURCES viewer/no_imgui/run_view_unavailable.cpp)
endif()
add_library(isotrace_viewer STATIC ${ISOTRACE_VIEWER_SOURCES})
target_link_libraries(isotrace_viewer PUBLIC isotrace_paths isotrace_report PRIVATE glm::glm)
if(TARGET PkgConfig::IMGUI)
  target_link_libraries(isotrace_viewer PRIVATE PkgConfig::IMGUI glfw)
endif()

# The subcommands as a library (tests call the same functions users run), and the executable.
isotrace_compare_part(isotrace_cli cli EXCLUDE ".*/main\\.cpp$"
  LIBS isotrace_report isotrace_paths isotrace_viewer CLI11::CLI11)
target_compile_definitions(isotrace_cli PRIVATE
  ISOTRACE_DATADIR="${CMAKE_INSTALL_DATADIR}/isotrace")
add_executable(isotrace cli/main.cpp)
target_link_libraries(isotrace PRIVATE isotrace_cli)
# Installed, the binary keeps the folders of the libraries it was linked with that are not the
# system's (NVRTC under /usr/local/cuda): without them it would not start outside the build.
set_target_properties(isotrace PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)

# What the tests of the whole command line link: every part.
add_library(isotrace_compare INTERFACE)
target_link_libraries(isotrace_compare INTERFACE isotrace_cli)
