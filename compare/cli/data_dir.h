// Where the scenes are when isotrace runs from an install: the data folder
// beside the executable's own, <prefix>/share/isotrace, found from /proc/self/exe, so that
// the same binary finds them under /usr, /usr/local or a DESTDIR, from any working folder.
#pragma once

#include <string>

namespace isotrace {

// `path` itself when it exists as given (a checkout, or the user's own file); else, for a
// relative path, the same path under the installed data folder when it exists there; else
// `path` unchanged, so that the error names what the user typed.
std::string resolve_data_path(const std::string& path);

}  // namespace isotrace
