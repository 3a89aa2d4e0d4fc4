#include "cuda_path/kernel_resources.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace isotrace::cuda {
namespace {

// The CUDA C++ Programming Guide's "Technical Specifications per Compute Capability": 64K
// 32-bit registers per SM for every architecture here, allocated per warp in units of 256;
// resident warps and blocks per SM as listed.
struct SmLimits {
  const char* arch;
  int max_warps;
  int max_blocks;
};
constexpr SmLimits kLimits[] = {
    {"sm_70", 64, 32}, {"sm_75", 32, 16}, {"sm_80", 64, 32}, {"sm_86", 48, 16},
    {"sm_87", 48, 16}, {"sm_89", 48, 24}, {"sm_90", 64, 32},
};
constexpr int kRegistersPerSm = 65536;
constexpr int kRegisterUnit = 256;  // registers are granted to a warp in multiples of this

// The whole number just before `after` on `line` (blanks between allowed), or -1.
int number_in(const std::string& line, const std::string& after) {
  const size_t at = line.find(after);
  if (at == std::string::npos) return -1;
  size_t start = at;
  while (start > 0 && line[start - 1] == ' ') --start;
  size_t digits = start;
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(line[digits - 1]))) --digits;
  if (digits == start) return -1;
  return std::stoi(line.substr(digits, start - digits));
}

}  // namespace

std::optional<KernelResources> parse_ptxas_log(const std::string& log, const std::string& kernel) {
  // ptxas prints, per entry function:
  //   ptxas info    : Compiling entry function 'march' for 'sm_90'
  //   ptxas info    : Function properties for march
  //   ptxas         .     96 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads
  //   ptxas info    : Used 22 registers, used 0 barriers, 96 bytes cumulative stack size
  // and after the entries, for each function they call (--cuda-libm outline's core_pow, ...):
  //   ptxas info    : Function properties for _ZN8isotrace4core8core_powEff
  //   ptxas         .     0 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads
  // The kernel's stack frame is its own; its spills are its own and, where the module holds no
  // other entry (the cuda path's modules hold one), its callees'.
  std::istringstream in(log);
  std::string line;
  enum class Section { other, kernel, callee } section = Section::other;
  std::string entry;  // the entry function being compiled
  int entries = 0, callee_stores = 0, callee_loads = 0;
  bool found = false;
  KernelResources r;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const size_t at = line.find("Compiling entry function '"); at != std::string::npos) {
      entry = line.substr(at + 26, line.find('\'', at + 26) - (at + 26));
      ++entries;
      section = entry == kernel ? Section::kernel : Section::other;
    }
    if (const size_t at = line.find("Function properties for "); at != std::string::npos) {
      const std::string name = line.substr(at + 24);
      section = name == kernel ? Section::kernel : name == entry ? Section::other : Section::callee;
    }
    if (section == Section::callee) {
      if (int n = number_in(line, "bytes spill stores"); n >= 0) callee_stores += n;
      if (int n = number_in(line, "bytes spill loads"); n >= 0) callee_loads += n;
      continue;
    }
    if (section != Section::kernel) continue;
    if (int n = number_in(line, "bytes stack frame"); n >= 0) r.stack_bytes = n;
    if (int n = number_in(line, "bytes spill stores"); n >= 0) r.spill_store_bytes = n;
    if (int n = number_in(line, "bytes spill loads"); n >= 0) r.spill_load_bytes = n;
    if (int n = number_in(line, "registers"); n >= 0 && line.find("Used") != std::string::npos) {
      r.registers = n;
      found = true;
    }
  }
  if (found && entries == 1) {
    r.spill_store_bytes += callee_stores;
    r.spill_load_bytes += callee_loads;
  }
  if (!found) return std::nullopt;
  return r;
}

bool add_occupancy(KernelResources& r, const std::string& arch, int block_threads) {
  const SmLimits* limits = nullptr;
  for (const SmLimits& l : kLimits)
    if (arch == l.arch) limits = &l;
  if (!limits || block_threads <= 0 || r.registers <= 0) return false;
  const int warps_per_block = warps_of_block(block_threads);
  const int per_warp = (r.registers * 32 + kRegisterUnit - 1) / kRegisterUnit * kRegisterUnit;
  const int by_registers = kRegistersPerSm / (per_warp * warps_per_block);
  const int by_threads = limits->max_warps / warps_per_block;
  const int blocks = std::min({by_registers, by_threads, limits->max_blocks});
  r.limited_by = blocks == by_registers ? "registers" : blocks == by_threads ? "threads" : "blocks";
  r.active_warps = blocks * warps_per_block;
  r.max_warps = limits->max_warps;
  return true;
}

}  // namespace isotrace::cuda
