// Checks before work: that an output can be written where the user asked, made before anything
// renders, so that a mistyped folder, a read-only one or an unknown extension costs
// milliseconds instead of a whole render. Each check names the file or folder as the user
// gave it and the option it came from, and leaves nothing behind: writability is tried with a
// probe that is removed at once (permission bits alone do not tell: root, ACLs, read-only
// mounts).
#pragma once

#include <string>

namespace isotrace {

// An image the CLI will write with write_image (common/image/image_file.h): a known extension
// (.exr or .png, or only .png when `png_only`), an existing folder that can be written, and no
// folder of that name in the way. Throws isotrace::Error with file `path` and key `key`.
void check_image_output(const std::string& path, const std::string& key, bool png_only = false);

// A file of any kind written by write_text_file (bench's FILE_PREFIX.csv): the folder exists
// and can be written, and no folder of that name is in the way.
void check_file_output(const std::string& path, const std::string& key);

// A folder that will be made (with its parents) or replaced by a folder staged beside it and
// renamed into place (compare/report/staged_folder.h): whatever part of it exists is a
// folder, the deepest existing one can be written, and so can the parent of an existing `dir`.
void check_folder_output(const std::string& dir, const std::string& key);

}  // namespace isotrace
