// The bytes of a scene file, checked before the TOML reader sees them. toml++ is only asked to
// read text that is no larger than kMaxSceneFileBytes, valid UTF-8, free of control characters
// (other than tab and line ends) and of byte-order marks after the first character, and free of
// the few shapes that break an assumption of toml++ 3.3's parser (scene_text.cpp lists them):
// its assertion and "unreachable" paths lie behind exactly those inputs, so none of them is
// reachable from a scene file.
#pragma once

#include <string>
#include <string_view>

namespace isotrace {

// `text` without a leading byte-order mark, ready for the TOML reader. Throws isotrace::Error
// naming `path` and the line and column (in characters) of the first offending character.
std::string_view checked_scene_text(std::string_view text, const std::string& path);

// The whole file at `path`, read through the size cap: a file larger than kMaxSceneFileBytes,
// or anything that is not a regular file (a FIFO, /dev/zero, a directory), is an
// isotrace::Error naming `path` and the cap before more than the cap has been read.
std::string read_scene_file(const std::string& path);

}  // namespace isotrace
