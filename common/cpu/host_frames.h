// What the two host paths (cpu and reference) share: the name of the processor they run on,
// and their timing, where a frame's "GPU time" is the render loop's own wall time (there is no
// device and no readback).
#pragma once

#include <algorithm>
#include <chrono>
#include <string>

#include "common/path.h"

namespace isotrace {

// "<model name from /proc/cpuinfo> x N threads"; N = hardware_concurrency when threads <= 0.
std::string host_processor_name(int threads);

// Runs render_once() for request.warmup dropped frames, then request.frames timed ones.
template <class RenderOnce>
FrameTimes time_host_frames(const RenderRequest& request, RenderOnce&& render_once) {
  FrameTimes times;
  const int total = std::max(request.warmup, 0) + std::max(request.frames, 1);
  for (int n = 0; n < total; ++n) {
    const auto start = std::chrono::steady_clock::now();
    render_once();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (n < request.warmup) continue;
    times.gpu_ms.push_back(ms);
    times.wall_ms.push_back(ms);
  }
  return times;
}

}  // namespace isotrace
