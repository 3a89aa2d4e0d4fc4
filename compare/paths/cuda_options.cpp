// Built only with the cuda path (compare/paths/cuda_options.h).
#ifdef ISOTRACE_HAVE_CUDA
#include "compare/paths/cuda_options.h"

#include <algorithm>
#include <tuple>

namespace isotrace {

cuda::CudaOptions cuda_options_of(const PathOptions& options) {
  cuda::CudaOptions o;
  o.math = options.cuda_math;
  o.libm = options.cuda_libm;
  o.occupancy_warps = options.cuda_occupancy;
  o.no_cache = options.no_cache;
  o.arch = options.arch;
  o.specialize = options.specialize;
  o.precision = options.precision;
  o.channels = options.channels;
  o.count_samples_only = options.count_samples_only;
  o.device = std::max(options.device, 0);
  std::tie(o.block_x, o.block_y) = cuda_block_of(options);
  return o;
}

}  // namespace isotrace
#endif
