# The cuda path. `cpu` tests need NVRTC only (no GPU, no driver) and run on CI; `gpu` tests
# need a device and skip, saying why, where there is none.
if(NOT ISOTRACE_HAVE_CUDA)
  return()
endif()

isotrace_add_gtest(isotrace_cuda_compile_tests LABEL cpu
  SOURCES scene_kernels_compile_test.cpp
  LIBS isotrace_cuda isotrace_common)
isotrace_add_gtest(isotrace_cuda_source_tests LABEL cpu
  SOURCES core_source_test.cpp kernel_source_test.cpp module_cache_test.cpp driver_probe_test.cpp
  LIBS isotrace_cuda isotrace_common)
isotrace_add_gtest(isotrace_cuda_gpu_tests LABEL gpu
  SOURCES cuda_vs_cpu_test.cpp
  LIBS isotrace_cuda isotrace_common)
