#include "compare/report/page_sources.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

bool is_plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("report.html: cannot read the picture " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool starts_with_ignoring_case(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i) {
    char c = s[i];
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if (c != prefix[i]) return false;
  }
  return true;
}

}  // namespace

PagePicture page_picture(const std::string& dir, const std::string& name,
                         const std::vector<std::string>& own_files) {
  PagePicture picture;
  if (!is_plain_name(name) ||
      std::find(own_files.begin(), own_files.end(), name) == own_files.end())
    return picture;
  const fs::path path = fs::path(dir) / name;
  // The link's own status: a symbolic link the report did not make is never followed.
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec || !fs::exists(status))
    throw Error("report.html: the picture " + path.string() + " is missing");
  if (!fs::is_regular_file(status))
    throw Error("report.html: the picture " + path.string() + " is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error("report.html: cannot read the picture " + path.string());
  if (size > kMaxEmbeddedBytes) {
    picture.kind = PagePicture::Kind::linked;
    return picture;
  }
  picture.kind = PagePicture::Kind::embedded;
  picture.bytes = read_bytes(path);
  return picture;
}

bool is_safe_link(const std::string& target) {
  if (target.empty()) return false;
  for (char c : target) {
    const unsigned char b = static_cast<unsigned char>(c);
    if (b <= 0x20 || b == 0x7F || c == '\\') return false;
  }
  if (starts_with_ignoring_case(target, "http://") || starts_with_ignoring_case(target, "https://"))
    return true;
  if (target[0] == '/') return false;  // an absolute path, or "//host/..." (another host)
  // A scheme is whatever comes before a ':' that precedes the first '/', '?' or '#'.
  const size_t colon = target.find(':');
  return colon == std::string::npos || colon > target.find_first_of("/?#");
}

}  // namespace isotrace
