// What the fuzz targets share: the input as text, and one way to report a finding. A finding
// is anything the project promises never happens (a crash, a non-isotrace exception, a broken
// invariant); it prints what was wrong and aborts, which libFuzzer (or the replay driver)
// records with the input that caused it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/error.h"

namespace isotrace::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "isotrace fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An Error must say where: a location inside the text it was given (line 0 allowed for errors
// about the whole input), under the file name it was given.
inline void check_location(const Error& e, std::string_view text, const std::string& file) {
  if (e.where().file != file) finding("error names file '" + e.where().file + "': " + e.format());
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  if (e.where().line < 0 || std::size_t(e.where().line) > lines)
    finding("error line outside the text: " + e.format());
  if (e.message().empty()) finding("error without a message");
}

}  // namespace isotrace::fuzz
