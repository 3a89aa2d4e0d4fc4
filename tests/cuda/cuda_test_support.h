// Shared by the cuda tests: where the sources are, which scenes exist, a private cache folder.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace::cuda_test {

// The repository root: $ISOTRACE_SOURCE_DIR when set (a bundle on a GPU host carries scenes/
// and common/march/ and sets it), else the source tree this binary was built from.
inline std::filesystem::path source_root() {
  if (const char* dir = std::getenv("ISOTRACE_SOURCE_DIR"); dir && *dir) return dir;
  return ISOTRACE_SOURCE_DIR;
}

// Every scene file under scenes/, recursively, sorted.
inline std::vector<std::filesystem::path> scene_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = source_root() / "scenes";
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline Plan plan_of(const std::string& relative_path) {
  return make_plan(load_scene((source_root() / relative_path).string()));
}

// A fresh, empty folder for this process (removed when the object dies), so that a test's
// cache never sees another test's modules or the user's.
class ScratchDir {
 public:
  ScratchDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "isotrace-cuda-XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace isotrace::cuda_test
