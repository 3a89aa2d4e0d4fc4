// CudaPath::render_to_device: the launch of CudaPath::render without its buffers and readback,
// for a caller that owns the destination (the viewer writes through CUDA-GL interop).
#include <array>

#include "common/device_scene.h"
#include "common/error.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/device_context.h"
#include "cuda_path/kernel_source.h"

namespace isotrace::cuda {

float CudaPath::render_to_device(const Plan& plan, const DeviceFrame& target) {
  const int width = plan.image.width, height = plan.image.height;
  if (width <= 0 || height <= 0)
    throw Error("cuda: image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " has no pixels",
                {plan.scene_path, 0, 0}, "image");
  context_->make_current();
  const Driver& d = context_->driver();
  const Module& module = module_for(plan);

  // As in render(): scene and parameters go to __constant__ memory, so a moved parameter or
  // camera re-uploads a few hundred bytes and recompiles nothing.
  const core::SceneData<float> scene =
      make_scene_data<float>(plan, SceneDataOptions{plan.shading.highlight_invalid});
  module.upload_global(kSceneSymbol, &scene, sizeof scene);
  std::array<float, kMaxParams> params{};
  const std::vector<float> values = plan.param_values();
  for (size_t i = 0; i < values.size() && i < params.size(); ++i) params[i] = values[i];
  module.upload_global(kParamsSymbol, params.data(), sizeof params);

  DeviceFrame pointers = target;
  void* args[] = {&pointers};
  const unsigned grid_x = unsigned((width + kBlockWidth - 1) / kBlockWidth);
  const unsigned grid_y = unsigned((height + kBlockHeight - 1) / kBlockHeight);
  const Event start(*context_), stop(*context_);
  start.record();
  ISOTRACE_CU(d, cuLaunchKernel(module.function(kKernelName), grid_x, grid_y, 1, kBlockWidth,
                                kBlockHeight, 1, 0, nullptr, args, nullptr));
  stop.record();
  const float ms = stop.elapsed_since(start);
  // Pins a fault inside the kernel to this frame (see render()).
  ISOTRACE_CU(d, cuCtxSynchronize());
  return ms;
}

}  // namespace isotrace::cuda
