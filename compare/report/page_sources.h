// What report.html takes in besides its Markdown's text: the pictures it embeds and the links
// it keeps. The Markdown carries names from outside (a scene's, a bench slice's), escaped
// (markdown_escape.h); should one still read as a picture or a link, the page must not turn it
// into a file of the machine read into the page ("![x](/proc/self/environ)", "/dev/zero") or a
// live script ("[t](javascript:...)"). So a picture is embedded only when it is one of the
// files the report itself wrote, and a link is kept only to a relative file or an http(s)
// address; anything else is shown as its text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace isotrace {

// The most bytes of one picture the page embeds (base64 makes it a third larger again).
inline constexpr std::uintmax_t kMaxEmbeddedBytes = std::uintmax_t(64) << 20;

struct PagePicture {
  enum class Kind {
    foreign,   // not one of the report's own files: never opened, shown as its alt text
    embedded,  // `bytes` holds the file
    linked,    // the report's own, but larger than kMaxEmbeddedBytes: a link to it instead
  };
  Kind kind = Kind::foreign;
  std::string bytes;
};

// Picture `name` of the page in `dir`. It is the report's own when `own_files` (the plain names
// of the files the report wrote into `dir`) lists it and it is a plain name itself: no '/' or
// '\', not "." or "..". Throws isotrace::Error when an own file is missing, is a symbolic link
// or is not a regular file: a page with a broken picture is not written.
PagePicture page_picture(const std::string& dir, const std::string& name,
                         const std::vector<std::string>& own_files);

// Whether a link to `target` may stand in the page: an http:// or https:// address, or a
// relative one (no scheme, not starting with '/' or '\'). Control characters, spaces and
// backslashes are refused anywhere, since browsers drop or reinterpret them ("java\tscript:").
bool is_safe_link(const std::string& target);

}  // namespace isotrace
