// A cache of compiled kernels on disk. NVRTC takes seconds per scene, so a module compiled
// once is kept, keyed by a hash of everything that decides the machine code: the generated
// source, the embedded core headers, the compile options, the target architecture and the
// NVRTC version. Nothing else (camera, image size, parameter values) is in the source, so
// moving a parameter never recompiles.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isotrace::cuda {

// 128-bit FNV-1a of `parts`, each prefixed by its length so that no two different lists of
// parts hash the same text; as 32 hex digits. Not cryptographic: the cache trusts its own disk.
std::string content_hash(const std::vector<std::string_view>& parts);

class ModuleCache {
 public:
  // $ISOTRACE_CACHE_DIR, else $XDG_CACHE_HOME/isotrace/cuda, else ~/.cache/isotrace/cuda,
  // else (no HOME) a folder under the system's temporary directory.
  static std::filesystem::path default_directory();

  explicit ModuleCache(std::filesystem::path directory = default_directory());

  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path file_for(const std::string& key) const;

  // The cached CUBIN for `key`, or nullopt when absent or not a CUBIN (an ELF file).
  std::optional<std::vector<char>> load(const std::string& key) const;

  // Writes atomically (temporary file, then rename), so a concurrent reader sees the whole
  // module or none. Returns false, without throwing, when the folder cannot be written: a
  // cache that cannot store only costs time.
  bool store(const std::string& key, const std::vector<char>& cubin) const;

  // ptxas's report of the module (registers, stack, spills: kernel_resources.h), kept beside
  // it because a cache hit compiles nothing and so has no log. Written and read like the CUBIN;
  // nullopt when absent.
  bool store_ptxas_log(const std::string& key, const std::string& log) const;
  std::optional<std::string> load_ptxas_log(const std::string& key) const;

 private:
  bool write_atomically(const std::filesystem::path& target, const char* data, size_t size) const;
  std::filesystem::path directory_;
};

}  // namespace isotrace::cuda
