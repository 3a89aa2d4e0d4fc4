# The cuda path. `cpu` tests need NVRTC only (no GPU, no driver) and run on CI; `gpu` tests
# need a device and skip, saying why, where there is none.
if(NOT ISOTRACE_HAVE_CUDA)
  return()
endif()

isotrace_add_gtest(isotrace_cuda_compile_tests LABEL cpu
  SOURCES scene_kernels_compile_test.cpp
  LIBS isotrace_cuda isotrace_common)
# ptxas's registers and spills of the poster and heavy scenes' kernels for sm_90, every math mode.
isotrace_add_gtest(isotrace_cuda_budget_tests LABEL cpu
  SOURCES kernel_budget_test.cpp
  LIBS isotrace_cuda isotrace_common)
isotrace_add_gtest(isotrace_cuda_source_tests LABEL cpu
  SOURCES core_source_test.cpp kernel_source_test.cpp module_cache_test.cpp driver_probe_test.cpp
          kernel_resources_test.cpp
  LIBS isotrace_cuda isotrace_common)
# Compiles the generated kernel with the host compiler at test time and runs it per pixel.
isotrace_add_gtest(isotrace_cuda_emulated_kernel_tests LABEL cpu
  SOURCES emulated_kernel_test.cpp
  LIBS isotrace_cuda isotrace_common ${CMAKE_DL_LIBS})
target_compile_definitions(isotrace_cuda_emulated_kernel_tests PRIVATE
  ISOTRACE_HOST_CXX="${CMAKE_CXX_COMPILER}")
isotrace_add_gtest(isotrace_cuda_gpu_tests LABEL gpu
  SOURCES cuda_vs_cpu_test.cpp
  LIBS isotrace_cuda isotrace_common)

# A stand-in libcuda.so.1 (no GPU behind it) so that CI runs the path's driver-side code. It is
# not named libcuda.so.1: NVRTC looks for a loaded library of that name and calls into it
# (segfaulting on the stand-in), so the tests point ISOTRACE_LIBCUDA at this file instead.
add_library(isotrace_fake_libcuda SHARED fake_libcuda.cpp)
target_include_directories(isotrace_fake_libcuda PRIVATE ${CUDAToolkit_INCLUDE_DIRS})
set_target_properties(isotrace_fake_libcuda PROPERTIES
  OUTPUT_NAME isotrace_fake_cuda SUFFIX ".so.1" LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fake_driver")
isotrace_add_gtest(isotrace_cuda_fake_driver_tests LABEL cpu
  SOURCES fake_driver_test.cpp
  LIBS isotrace_cuda isotrace_common ${CMAKE_DL_LIBS})
target_compile_definitions(isotrace_cuda_fake_driver_tests PRIVATE
  ISOTRACE_FAKE_LIBCUDA="$<TARGET_FILE:isotrace_fake_libcuda>")
add_dependencies(isotrace_cuda_fake_driver_tests isotrace_fake_libcuda)
