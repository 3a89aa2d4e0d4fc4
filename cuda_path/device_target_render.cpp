// CudaPath::render_to_device: the launch of CudaPath::render without its buffers and readback,
// for a caller that owns the destination (the viewer writes through CUDA-GL interop).
#include "common/error.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/device_context.h"
#include "cuda_path/kernel_source.h"

namespace isotrace::cuda {

float CudaPath::render_to_device(const Plan& plan, const DeviceFrame& target) {
  // The target is the nine buffers of the full set (the viewer's packed buffer).
  if (options_.channels != ChannelSet::full)
    throw Error("cuda: rendering into a caller's buffers writes --channels full, not " +
                    std::string(name_of(options_.channels)),
                {}, "--channels");
  const Module& module = prepare_launch(plan);
  const int width = plan.image.width, height = plan.image.height;
  const Driver& d = context_->driver();

  DeviceFrame pointers = target;
  void* args[] = {&pointers};
  const unsigned grid_x = grid_size(width, options_.block_x);
  const unsigned grid_y = grid_size(height, options_.block_y);
  const Event start(*context_), stop(*context_);
  start.record();
  ISOTRACE_CU(
      d, cuLaunchKernel(module.function(kKernelName), grid_x, grid_y, 1, unsigned(options_.block_x),
                        unsigned(options_.block_y), 1, 0, nullptr, args, nullptr));
  stop.record();
  const float ms = stop.elapsed_since(start);
  // Pins a fault inside the kernel to this frame (see render()).
  ISOTRACE_CU(d, cuCtxSynchronize());
  return ms;
}

}  // namespace isotrace::cuda
