#include "common/image/output_check.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"
#include "common/image/atomic_file.h"
#include "common/interrupt/interrupt_cleanup.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

fs::path folder_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// Creates and removes a file in `folder`: the one test of writability that holds for root,
// ACLs and read-only mounts alike. Empty when it worked, else the system's reason.
std::string write_probe(const fs::path& folder) {
  const std::string probe = temporary_name_for((folder / ".isotrace-probe").string());
  const RemovedOnInterrupt removed_on_interrupt(probe, RemovedOnInterrupt::Kind::file);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

void check_writable_folder(const fs::path& folder, const std::string& path,
                           const std::string& key) {
  std::error_code ec;
  if (!fs::exists(folder, ec))
    throw Error("cannot write: folder '" + folder.string() + "' does not exist", {path}, key);
  if (!fs::is_directory(folder, ec))
    throw Error("cannot write: '" + folder.string() + "' is not a folder", {path}, key);
  if (const std::string why = write_probe(folder); !why.empty())
    throw Error("cannot write in folder '" + folder.string() + "': " + why, {path}, key);
}

}  // namespace

void check_image_output(const std::string& path, const std::string& key, bool png_only) {
  if (path.empty()) throw Error("no output file name given", {}, key);
  const std::string ext = lower_extension(path);
  const char* expected =
      png_only ? "expected .png" : "expected .exr (all channels) or .png (preview)";
  if (ext != ".png" && (png_only || ext != ".exr")) {
    const std::string what =
        ext.empty() ? "no file extension" : "unknown image format '" + ext + "'";
    throw Error(what + ": " + expected, {path}, key);
  }
  check_file_output(path, key);
}

void check_file_output(const std::string& path, const std::string& key) {
  if (path.empty()) throw Error("no output file name given", {}, key);
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw Error("cannot write: a folder of that name exists", {path}, key);
  check_writable_folder(folder_of(path), path, key);
}

void check_folder_output(const std::string& dir, const std::string& key) {
  if (dir.empty()) throw Error("no output folder given", {}, key);
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec).lexically_normal();
  if (existing.filename().empty()) existing = existing.parent_path();  // "out/" or "out/."
  const fs::path asked = existing;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw Error("cannot make the folder: '" + existing.string() + "' is not a folder", {dir}, key);
  // An existing folder is replaced by a sibling renamed into place, so its parent must be
  // writable as well as the folder itself (the user's own files in it are moved across).
  if (existing == asked && asked.has_parent_path()) {
    if (const std::string why = write_probe(asked.parent_path()); !why.empty())
      throw Error("cannot replace the folder: its parent '" + asked.parent_path().string() +
                      "' cannot be written: " + why,
                  {dir}, key);
  }
  if (const std::string why = write_probe(existing); !why.empty())
    throw Error("cannot write in folder '" + existing.string() + "': " + why, {dir}, key);
}

}  // namespace isotrace
