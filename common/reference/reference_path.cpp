#include "common/reference/reference_path.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

namespace isotrace {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown CPU";
}

}  // namespace

std::string ReferencePath::device() const {
  const int threads =
      options_.threads > 0 ? options_.threads : int(std::thread::hardware_concurrency());
  return cpu_model() + " x " + std::to_string(threads) + " threads (double, interval arithmetic)";
}

RenderResult ReferencePath::render(const Plan& plan, const RenderRequest& request) {
  RenderResult result;
  const int total = std::max(request.warmup, 0) + std::max(request.frames, 1);
  for (int n = 0; n < total; ++n) {
    const auto start = std::chrono::steady_clock::now();
    last_ = render_reference(plan, options_);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (n < request.warmup) continue;
    result.times.gpu_ms.push_back(ms);
    result.times.wall_ms.push_back(ms);
  }
  result.frame = reference_frame(plan, last_);
  result.frame.metadata["device"] = device();
  return result;
}

}  // namespace isotrace
