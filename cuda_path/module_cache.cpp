#include "cuda_path/module_cache.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "common/interrupt/interrupt_cleanup.h"

namespace isotrace::cuda {
namespace {

using u128 = unsigned __int128;

// FNV-1a, 128-bit: offset basis and prime from the FNV reference.
constexpr u128 kFnvOffset = (u128(0x6c62272e07bb0142ull) << 64) | 0x62b821756295c58dull;
constexpr u128 kFnvPrime = (u128(1) << 88) | 0x13bull;

void mix(u128& h, std::string_view bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kFnvPrime;
  }
}

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

}  // namespace

std::string content_hash(const std::vector<std::string_view>& parts) {
  u128 h = kFnvOffset;
  for (std::string_view part : parts) {
    const std::string length = std::to_string(part.size()) + ":";
    mix(h, length);
    mix(h, part);
  }
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", (unsigned long long)(h >> 64),
                (unsigned long long)h);
  return out;
}

std::filesystem::path ModuleCache::default_directory() {
  if (const char* dir = env("ISOTRACE_CACHE_DIR")) return dir;
  if (const char* xdg = env("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "isotrace/cuda";
  if (const char* home = env("HOME")) return std::filesystem::path(home) / ".cache/isotrace/cuda";
  return std::filesystem::temp_directory_path() / "isotrace-cache/cuda";
}

ModuleCache::ModuleCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

std::filesystem::path ModuleCache::file_for(const std::string& key) const {
  return directory_ / (key + ".cubin");
}

std::optional<std::vector<char>> ModuleCache::load(const std::string& key) const {
  std::ifstream in(file_for(key), std::ios::binary);
  if (!in) return std::nullopt;
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A CUBIN is an ELF file; anything else (a truncated or foreign file) is a miss.
  if (bytes.size() < 4 || bytes[0] != 0x7f || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F')
    return std::nullopt;
  return bytes;
}

bool ModuleCache::store(const std::string& key, const std::vector<char>& cubin) const {
  return write_atomically(file_for(key), cubin.data(), cubin.size());
}

bool ModuleCache::store_ptxas_log(const std::string& key, const std::string& log) const {
  return write_atomically(directory_ / (key + ".ptxas.txt"), log.data(), log.size());
}

std::optional<std::string> ModuleCache::load_ptxas_log(const std::string& key) const {
  std::ifstream in(directory_ / (key + ".ptxas.txt"), std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool ModuleCache::write_atomically(const std::filesystem::path& target, const char* data,
                                   size_t size) const {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) return false;
  // Unique per process and per call, so two writers never share a temporary file.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  // An interrupt while the module is written leaves no temporary file in the cache.
  const RemovedOnInterrupt removed_on_interrupt(tmp.string(), RemovedOnInterrupt::Kind::file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(data, std::streamsize(size));
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace isotrace::cuda
