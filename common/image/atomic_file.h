// Every image is written under a temporary name in its own directory and renamed into place,
// so a reader never sees a half-written file and a failed write leaves nothing behind: a
// rename within one file system replaces the target in one step (POSIX rename(2)).
#pragma once

#include <functional>
#include <string>

namespace isotrace {

// Calls write(temp_path) and renames temp_path to path. If write throws or the rename fails,
// the temporary file is removed, an existing file at `path` is left untouched, and an
// isotrace::Error naming `path` is thrown. The directory must exist: it is not created, so a
// mistyped output folder is an error rather than a silently made tree.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temp_path)>& write);

// The temporary name used for `path`: same directory, "<name>.tmp.<pid>.<n>" (ignored by git).
std::string temporary_name_for(const std::string& path);

}  // namespace isotrace
