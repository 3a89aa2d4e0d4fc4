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
#include "tests/support/scene_files.h"

namespace isotrace::cuda_test {

using test_support::plan_of;
using test_support::scene_files;
using test_support::source_root;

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
