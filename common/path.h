// One interface, several back ends (pbrt's ParallelFor idea): cpu, glsl, glsl-compute, cuda
// and reference all render a Plan into Frames, and timing belongs to the interface.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/image/frame.h"
#include "common/path_ids.h"
#include "common/plan.h"

namespace isotrace {

// Times of the measured frames (warm-up dropped), in milliseconds.
struct FrameTimes {
  std::vector<double> gpu_ms;   // GPU time per frame (GL timer queries, CUDA events);
                                // for cpu paths, the render loop's own time
  std::vector<double> wall_ms;  // host wall time per frame, readback included
  // The GPU paths: the same frames issued back to back between one pair of events (or GL
  // timestamps), that time over their number: a frame's cost without a clock read around each.
  // NaN where a path has no such clock (cpu).
  double back_to_back_ms = std::numeric_limits<double>::quiet_NaN();
  int back_to_back_frames = 0;
  // An empty kernel (or compute shader) over the same grid, between the same pair of events a
  // frame is timed with, median over the frames: the launch and timing overhead inside every
  // gpu_ms. NaN where a path has none.
  double empty_kernel_ms = std::numeric_limits<double>::quiet_NaN();
};

struct RenderRequest {
  int warmup = 0;  // frames rendered and dropped before timing
  int frames = 1;  // frames timed; the last one is returned
  // The GPU paths: also time the frames back to back and an empty kernel over the same grid
  // (FrameTimes::back_to_back_ms, empty_kernel_ms). The bench asks for them; a render need not.
  bool overheads = false;
};

struct RenderResult {
  Frame frame;
  FrameTimes times;
};

class Path {
 public:
  virtual ~Path() = default;
  virtual std::string name() const = 0;    // "cpu", "glsl", ...
  virtual std::string device() const = 0;  // e.g. "NVIDIA H100 80GB HBM3", "llvmpipe (LLVM 15)"
  // Builds whatever the plan needs (programs, kernels) and renders. Throws isotrace::Error.
  virtual RenderResult render(const Plan& plan, const RenderRequest& request) = 0;
};

}  // namespace isotrace
