#include "common/cpu/host_frames.h"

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

std::string host_processor_name(int threads) {
  const int n = threads > 0 ? threads : int(std::thread::hardware_concurrency());
  return cpu_model() + " x " + std::to_string(n) + " threads";
}

}  // namespace isotrace
