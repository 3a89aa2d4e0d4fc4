# cuda_path/: NVRTC compile of the generated kernel, driver-API launch, events, interop.
# Built only when NVRTC and cuda.h are found; libcuda itself is loaded at run time.
file(GLOB_RECURSE ISOTRACE_CUDA_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(isotrace_cuda STATIC ${ISOTRACE_CUDA_SOURCES})
target_include_directories(isotrace_cuda PRIVATE ${CUDAToolkit_INCLUDE_DIRS})
target_link_libraries(isotrace_cuda PUBLIC isotrace_common PRIVATE CUDA::nvrtc ${CMAKE_DL_LIBS})
target_compile_definitions(isotrace_cuda PUBLIC ISOTRACE_HAVE_CUDA=1)
