#include "compare/cli/data_dir.h"

#include <filesystem>

namespace isotrace {

std::string resolve_data_path(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return path;
  // ISOTRACE_DATADIR is CMAKE_INSTALL_DATADIR/isotrace relative to the prefix; bin/ is one
  // level below the prefix (CMAKE_INSTALL_BINDIR).
  const fs::path installed = exe.parent_path().parent_path() / ISOTRACE_DATADIR / path;
  return fs::exists(installed, ec) ? installed.string() : path;
}

}  // namespace isotrace
