#include "compare/report/staged_folder.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc 2.28 and later)
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"
#include "common/interrupt/interrupt_cleanup.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

// Absolute, without "." or "..", and with symbolic links resolved: a report folder reached
// through a link is replaced where it lies, and the link stays.
fs::path normalised(const std::string& dir) {
  fs::path p = fs::weakly_canonical(fs::absolute(dir));
  if (p.filename().empty()) p = p.parent_path();  // "out/" or "out/."
  return p;
}

// Swaps two folders in one step where the file system can, else renames the old one aside
// and the new one into place. Returns the path that now holds the old folder (to remove), or
// empty when `target` did not exist.
std::string swap_into_place(const std::string& staging, const std::string& target,
                            const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(target, ec)) {
    if (::rename(staging.c_str(), target.c_str()) != 0)
      throw Error(std::string("cannot move the new report into place: ") + std::strerror(errno),
                  {dir}, "-o");
    return "";
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0)
    return staging;
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
    throw Error(std::string("cannot swap the new report into place: ") + std::strerror(errno),
                {dir}, "-o");
  const std::string aside = staging + ".old";
  if (::rename(target.c_str(), aside.c_str()) != 0)
    throw Error(std::string("cannot move the earlier report aside: ") + std::strerror(errno), {dir},
                "-o");
  if (::rename(staging.c_str(), target.c_str()) != 0) {
    const int saved = errno;
    ::rename(aside.c_str(), target.c_str());  // put the earlier report back
    throw Error(std::string("cannot move the new report into place: ") + std::strerror(saved),
                {dir}, "-o");
  }
  return aside;
}

}  // namespace

StagedFolder::StagedFolder(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  const fs::path target = normalised(dir);
  target_ = target.string();
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw Error("cannot write the report: not a folder", {dir}, "-o");
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error("cannot create the report's parent folder: " + ec.message(), {dir}, "-o");
  staging_ = target_ + ".incomplete." + std::to_string(::getpid());
  fs::remove_all(staging_, ec);  // left by an earlier process of this pid, killed
  removed_on_interrupt_ =
      std::make_unique<RemovedOnInterrupt>(staging_, RemovedOnInterrupt::Kind::folder);
  if (::mkdir(staging_.c_str(), 0777) != 0)
    throw Error(std::string("cannot create the report folder: ") + std::strerror(errno), {dir},
                "-o");
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::commit(const std::vector<std::string>& earlier_report) {
  const InterruptsDeferred deferred;
  std::error_code ec;
  std::vector<std::string> carried;  // the user's entries moved into the staging folder
  try {
    std::vector<std::string> names;  // listed first: the loop below moves entries out
    if (fs::is_directory(target_, ec))
      for (const fs::directory_entry& e : fs::directory_iterator(target_))
        names.push_back(e.path().filename().string());
    for (const std::string& name : names) {
      const bool earlier =
          std::find(earlier_report.begin(), earlier_report.end(), name) != earlier_report.end();
      const fs::path moved = fs::path(staging_) / name;
      if (earlier || fs::exists(moved)) continue;  // the new report's file of that name wins
      fs::rename(fs::path(target_) / name, moved, ec);
      if (ec)
        throw Error("cannot carry '" + name + "' over to the new report: " + ec.message(), {dir_},
                    "-o");
      carried.push_back(name);
    }
    const std::string old = swap_into_place(staging_, target_, dir_);
    committed_ = true;
    // From here the staging name, if it still exists, holds the earlier report.
    removed_on_interrupt_.reset();
    if (!old.empty()) fs::remove_all(old, ec);
  } catch (...) {
    // The earlier report stays; the user's files go back to it before the staging folder
    // (and with it this run's files) is removed.
    for (const std::string& name : carried)
      fs::rename(fs::path(staging_) / name, fs::path(target_) / name, ec);
    throw;
  }
}

}  // namespace isotrace
