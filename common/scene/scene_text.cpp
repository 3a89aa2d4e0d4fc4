#include "common/scene/scene_text.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "common/error.h"
#include "common/scene/scene_limits.h"

namespace isotrace {
namespace {

std::string hex_byte(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

std::string code_point_name(unsigned cp) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", cp);
  std::string name = buf;
  switch (cp) {
    case 0x00: return name + " (NUL)";
    case 0x0D: return name + " (carriage return)";
    case 0x1B: return name + " (escape)";
    case 0x7F: return name + " (delete)";
    default: return name;
  }
}

std::string size_text(std::size_t bytes) {
  return std::to_string(bytes) + " bytes";
}

// Walks the text one UTF-8 character at a time, keeping the line and column of the current
// character, and stops at the first one the TOML reader must not see.
class TextChecker {
 public:
  TextChecker(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  void run() {
    while (at_ < text_.size()) {
      const std::size_t start = at_;
      const unsigned cp = next_code_point();
      if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0)) {
        const bool allowed = cp == '\t' || cp == '\n' ||
                             (cp == '\r' && at_ < text_.size() && text_[at_] == '\n');
        if (!allowed) {
          fail(cp == '\r' ? "a carriage return not followed by a line feed is not allowed in a "
                            "scene file (line ends are LF or CR LF)"
                          : "control character " + code_point_name(cp) +
                                " is not allowed in a scene file");
        }
      }
      if (cp == 0xFEFF && start != 0)
        fail("a byte-order mark (U+FEFF) is allowed only as the first character of a scene file");
      if (cp == '\n') {
        ++line_;
        column_ = 1;
      } else if (start != 0 || cp != 0xFEFF) {  // a leading mark takes no column, as in editors
        ++column_;
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(message, SourceLocation{path_, line_, column_});
  }

  unsigned char byte(std::size_t i) const { return static_cast<unsigned char>(text_[i]); }

  // The code point at at_, which moves past it; an Error for anything that is not UTF-8
  // (overlong forms, surrogates and values above U+10FFFF included).
  unsigned next_code_point() {
    const unsigned char lead = byte(at_);
    if (lead < 0x80) {
      ++at_;
      return lead;
    }
    int length = 0;
    unsigned cp = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      cp = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      cp = lead & 0x0F;
      if (lead == 0xE0) lo = 0xA0;  // below is overlong
      if (lead == 0xED) hi = 0x9F;  // above are the UTF-16 surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      cp = lead & 0x07;
      if (lead == 0xF0) lo = 0x90;  // below is overlong
      if (lead == 0xF4) hi = 0x8F;  // above is beyond U+10FFFF
    } else {
      fail("invalid UTF-8: byte " + hex_byte(lead) +
           " cannot start a character; scene files are UTF-8 text");
    }
    for (int k = 1; k < length; ++k) {
      const std::size_t i = at_ + std::size_t(k);
      const unsigned char min = k == 1 ? lo : 0x80, max = k == 1 ? hi : 0xBF;
      if (i >= text_.size() || byte(i) < min || byte(i) > max)
        fail("invalid UTF-8: the character starting with byte " + hex_byte(lead) +
             " is cut short or malformed; scene files are UTF-8 text");
      cp = (cp << 6) | (byte(i) & 0x3F);
    }
    at_ += std::size_t(length);
    return cp;
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t at_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::string_view checked_scene_text(std::string_view text, const std::string& path) {
  if (text.size() > kMaxSceneFileBytes)
    throw Error("the scene is " + size_text(text.size()) + "; a scene file may have at most " +
                    size_text(kMaxSceneFileBytes) + " (1 MiB)",
                SourceLocation{path, 0, 0});
  TextChecker(text, path).run();
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

std::string read_scene_file(const std::string& path) {
  const SourceLocation at{path, 0, 0};
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below refuses it at once.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) throw Error("no such scene file", at);
    throw Error(std::string("cannot open the scene file for reading: ") + std::strerror(err), at);
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};

  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw Error(std::string("cannot read the scene file: ") + std::strerror(errno), at);
  if (S_ISDIR(st.st_mode)) throw Error("is a directory, not a scene file", at);
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISFIFO(st.st_mode)  ? "a FIFO (named pipe)"
                       : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw Error(std::string("is ") + kind + ", not a regular file; a scene must be a file of at most " +
                    size_text(kMaxSceneFileBytes),
                at);
  }
  if (std::uint64_t(st.st_size) > kMaxSceneFileBytes)
    throw Error("the scene file is " + size_text(std::size_t(st.st_size)) +
                    "; a scene file may have at most " + size_text(kMaxSceneFileBytes) + " (1 MiB)",
                at);
  // Read through the cap, not through st_size: a file that grows while it is read still stops
  // one byte past the cap.
  std::string text(kMaxSceneFileBytes + 1, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::string("cannot read the scene file: ") + std::strerror(errno), at);
    if (n == 0) break;
    got += std::size_t(n);
  }
  if (got > kMaxSceneFileBytes)
    throw Error("the scene file is larger than " + size_text(kMaxSceneFileBytes) +
                    "; a scene file may have at most that (1 MiB)",
                at);
  text.resize(got);
  text.shrink_to_fit();
  return text;
}

}  // namespace isotrace
