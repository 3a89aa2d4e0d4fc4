# The `isotrace` binary as a user meets it: what its command line refuses and how it says so,
# and how it fails (signals, a full disk, a GPU that goes away). Each test runs the real
# binary as a child process (tests/support/child_process.h), on the cpu path at toy sizes.
isotrace_add_gtest(isotrace_cli_tests LABEL cpu
  SOURCES refusals_test.cpp output_checks_test.cpp progress_test.cpp
  LIBS isotrace_compare nlohmann_json::nlohmann_json)
target_compile_definitions(isotrace_cli_tests PRIVATE ISOTRACE_BINARY="$<TARGET_FILE:isotrace>")
add_dependencies(isotrace_cli_tests isotrace)

# GPU-side failures, injected where no GPU is: the stand-in libcuda of tests/cuda steered by
# $ISOTRACE_FAKE_CUDA_FAIL, and an EGL shim LD_PRELOADed in front of the real libEGL.
target_sources(isotrace_cli_tests PRIVATE faults_test.cpp)
add_library(isotrace_egl_fault_shim SHARED egl_fault_shim.cpp)
target_link_libraries(isotrace_egl_fault_shim PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(isotrace_egl_fault_shim PRIVATE ${OPENGL_EGL_INCLUDE_DIRS})
add_dependencies(isotrace_cli_tests isotrace_egl_fault_shim)
target_compile_definitions(isotrace_cli_tests PRIVATE
  ISOTRACE_EGL_FAULT_SHIM="$<TARGET_FILE:isotrace_egl_fault_shim>")
if(ISOTRACE_HAVE_CUDA)  # tests/cuda, read after this folder, defines the stand-in
  add_dependencies(isotrace_cli_tests isotrace_fake_libcuda)
  target_compile_definitions(isotrace_cli_tests PRIVATE
    ISOTRACE_FAKE_LIBCUDA="$<TARGET_FILE:isotrace_fake_libcuda>")
endif()
