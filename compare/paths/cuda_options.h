// The cuda path's options for a run's PathOptions: what the path table's factory makes the path
// with, and what `check --emit cuda` and `check --cubin` generate and compile, so that both
// show the kernel a render would run. Only in a build with the cuda path.
#pragma once

#include "compare/harness/path_options.h"
#include "cuda_path/cuda_path.h"

namespace isotrace {

// An isotrace::Error for a bad --cuda-block.
cuda::CudaOptions cuda_options_of(const PathOptions& options);

}  // namespace isotrace
