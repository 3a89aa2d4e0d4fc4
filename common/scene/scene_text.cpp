#include "common/scene/scene_text.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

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
    case 0x00:
      return name + " (NUL)";
    case 0x0D:
      return name + " (carriage return)";
    case 0x1B:
      return name + " (escape)";
    case 0x7F:
      return name + " (delete)";
    default:
      return name;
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
        const bool allowed =
            cp == '\t' || cp == '\n' || (cp == '\r' && at_ < text_.size() && text_[at_] == '\n');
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

bool is_bare_key_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// The second pass: the places where toml++ 3.3 *assumes* something of the next character
// instead of checking it. Each assumption that fails is an assertion in a debug build and
// undefined behaviour (an "unreachable" point, or a false __builtin_assume) in a release one,
// and each was reached by fuzzing (docs/fuzzing.md):
//   - its table-header reader hands the character after "[" or "[[" (and blanks) to its key
//     reader, which assumes a key starts there: "[[[a]]", "[&", "[=" break that;
//   - its array reader assumes that what follows "[" or "," (after blanks, line ends and
//     comments) is a value or "]": "[1.5,}" breaks that;
//   - its value reader, having read a date and a space, assumes a time follows the next digit:
//     "1979-05-27 7" breaks that;
//   - its test for non-ASCII whitespace reaches an "unreachable" point for most code points in
//     U+00A1..U+0499, U+2CCE..U+30C7 and U+FBF6..U+FEFE (a generator bug in its Unicode
//     tables), and it is asked about every character outside strings and comments, and about
//     the character that resumes a line continued by a backslash in a multi-line string.
// So the text is walked as toml++ reads it (statements at line starts at the top level;
// strings, comments and arrays that span lines skipped whole) and refused, with a message of
// its own, wherever one of those assumptions would be broken. Valid TOML 1.0 is refused at one
// place only: a continued line that resumes with a non-ASCII character; the message says how
// to write it instead. Everything else is toml++'s to judge. The text is valid UTF-8 without
// control characters by now, and every TOML delimiter is ASCII.
class TomlAssumptionChecker {
 public:
  TomlAssumptionChecker(std::string_view text, const std::string& path)
      : text_(text), path_(path) {}

  void run() {
    while (at_ < text_.size()) {
      skip_blanks();
      if (at_ >= text_.size()) break;
      const char c = text_[at_];
      if (c == '\n') {
        ++at_;
      } else if (c == '#') {
        skip_comment();
      } else if (c == '[') {
        check_header();
        skip_statement(/*spans_lines=*/false);
      } else {
        skip_statement(/*spans_lines=*/true);
      }
    }
  }

 private:
  static bool is_ascii(char c) { return static_cast<unsigned char>(c) < 0x80; }
  static bool is_blank(char c) { return c == ' ' || c == '\t'; }

  void skip_blanks() {
    while (at_ < text_.size() && is_blank(text_[at_])) ++at_;
  }
  void skip_comment() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }

  [[noreturn]] void fail_non_ascii(std::size_t i) const {
    throw Error(
        "a non-ASCII character outside a string or a comment; TOML keys and values other than "
        "strings are ASCII (a key with other characters is written quoted, \"...\")",
        location_of(i));
  }

  void check_header() {
    std::size_t i = at_ + 1;
    const std::size_t first = i;
    while (i < text_.size() && is_blank(text_[i])) ++i;
    if (i < text_.size() && text_[i] == '[') {
      if (i != first) return;  // "[ [": toml++ reports it as an error of its own
      ++i;
      while (i < text_.size() && is_blank(text_[i])) ++i;
    }
    if (i >= text_.size()) return;
    const char c = text_[i];
    if (is_bare_key_character(c) || c == '"' || c == '\'' || c == ']') return;
    if (!is_ascii(c)) fail_non_ascii(i);
    const std::string found = c == '\n' ? "the end of the line" : std::string("'") + c + "'";
    throw Error(
        "a table header must begin with a key (letters, digits, _ and -, or a quoted key), "
        "found " +
            found,
        location_of(i));
  }

  // Past the end of the statement at at_: its line, and for a key = value the following lines
  // too while an array (or an inline table) is open. Strings and comments are skipped whole,
  // so neither a bracket nor a line end inside one counts. Where a value begins, anything but
  // a string, an array or an inline table is one token up to the next space, line end, ']',
  // '}', ',' or '#', as toml++ reads it: quotes and brackets inside it ("64abc'[x") are just
  // characters of the token.
  void skip_statement(bool spans_lines) {
    std::vector<char> open;   // the brackets of the value still open, innermost last
    bool in_value = false;    // past the '=' (or inside an array), rather than in a key
    bool token_start = true;  // where a key or a value may begin
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if ((c == '"' || c == '\'') && (!in_value || token_start)) {
        skip_string();
        token_start = false;
        continue;
      }
      if (!is_ascii(c)) fail_non_ascii(at_);
      if (spans_lines && in_value && token_start && !ends_value_token(c) && c != '[' && c != '{') {
        skip_value_token();
        token_start = false;
        continue;
      }
      ++at_;
      if (c == '#') {
        skip_comment();
      } else if (c == '\n') {
        if (!spans_lines || open.empty()) return;
        token_start = true;
      } else if (is_blank(c)) {
        token_start = true;
      } else if (!spans_lines) {
        token_start = false;
      } else if (c == '=') {
        in_value = token_start = true;
      } else if (c == '[' || c == '{') {
        open.push_back(c);
        in_value = c == '[';
        token_start = true;
        if (c == '[') check_array_element();
      } else if ((c == ']' || c == '}') && !open.empty()) {
        open.pop_back();
        in_value = true;
        token_start = false;
      } else if (c == ',' && !open.empty()) {
        in_value = open.back() == '[';
        token_start = true;
        if (in_value) check_array_element();
      } else {
        token_start = false;
      }
    }
  }

  static bool ends_value_token(char c) {
    return is_blank(c) || c == '\n' || c == '\r' || c == ']' || c == '}' || c == ',' || c == '#';
  }

  // The value token at at_ (a number, date, boolean, inf or nan, or something that is none of
  // them), to its end. toml++ asks its whitespace test about each of its characters, so each
  // must be ASCII. And when the token has ten characters (underscores aside) with '-' fifth and
  // eighth, like a date, toml++ reads on past one space as a date-time: a single digit and then
  // the token's end there break its assumption that more follows.
  void skip_value_token() {
    int counted = 0;
    char chars[10] = {};
    for (; at_ < text_.size() && !ends_value_token(text_[at_]); ++at_) {
      if (!is_ascii(text_[at_])) fail_non_ascii(at_);
      if (text_[at_] == '_') continue;
      if (counted < 10) chars[counted] = text_[at_];
      ++counted;
    }
    const std::size_t j = at_;
    if (counted == 10 && chars[0] >= '0' && chars[0] <= '9' && chars[4] == '-' && chars[7] == '-' &&
        j + 2 < text_.size() && text_[j] == ' ' && text_[j + 1] >= '0' && text_[j + 1] <= '9' &&
        ends_value_token(text_[j + 2]))
      throw Error(
          "a date followed by a space and a single digit; a date-time is written "
          "1979-05-27 07:32:00 or 1979-05-27T07:32:00",
          location_of(j + 1));
  }

  // Where an array expects its next element (after "[" or ","), toml++ skips blanks, line ends
  // and comments and then assumes that what follows is a value or "]"; a "}" breaks that.
  void check_array_element() const {
    std::size_t i = at_;
    while (i < text_.size()) {
      if (is_blank(text_[i]) || text_[i] == '\n' || text_[i] == '\r') {
        ++i;
      } else if (text_[i] == '#') {
        while (i < text_.size() && text_[i] != '\n') ++i;
      } else {
        break;
      }
    }
    if (i < text_.size() && text_[i] == '}')
      throw Error("an array expects a value or ']' here, found '}'", location_of(i));
  }

  // A basic ("...", with escapes) or literal ('...') string, single- or multi-line, from its
  // opening quote at at_ to just past its closing one (or the line end or the end of the text,
  // where an unterminated one stops toml++ too).
  void skip_string() {
    const char quote = text_[at_];
    const bool basic = quote == '"';
    const std::string triple(3, quote);
    const bool multi_line = text_.substr(at_, 3) == triple;
    at_ += multi_line ? 3 : 1;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (basic && c == '\\') {
        if (multi_line)
          skip_escape_in_multi_line_string();
        else
          at_ += 2;
        continue;
      }
      if (!multi_line && c == '\n') return;
      if (c == quote && (!multi_line || text_.substr(at_, 3) == triple)) {
        at_ += multi_line ? 3 : 1;
        // """a"""" is a quote then the end: up to two more quotes belong to the content.
        for (int extra = 0; multi_line && extra < 2 && at_ < text_.size() && text_[at_] == quote;
             ++extra)
          ++at_;
        return;
      }
      ++at_;
    }
  }

  // The backslash at at_ in a multi-line basic string. toml++ asks whether the character after
  // it is whitespace, and after a line-ending backslash whether the first character of the
  // resumed text is: both must be ASCII for that question to be safe.
  void skip_escape_in_multi_line_string() {
    const std::size_t next = at_ + 1;
    if (next >= text_.size()) {
      at_ = next;
      return;
    }
    if (!is_ascii(text_[next]))
      throw Error(
          "a backslash followed by a non-ASCII character in a multi-line string; the escapes "
          "are \\b \\t \\n \\f \\r \\\" \\\\ \\uXXXX and \\UXXXXXXXX",
          location_of(next));
    if (!is_blank(text_[next]) && text_[next] != '\n' && text_[next] != '\r') {
      at_ = next + 1;  // an ordinary escape; whether it is a valid one is toml++'s to judge
      return;
    }
    std::size_t i = next;
    while (i < text_.size() && (is_blank(text_[i]) || text_[i] == '\n' || text_[i] == '\r')) ++i;
    if (i < text_.size() && !is_ascii(text_[i]))
      throw Error(
          "a line continued with a backslash in a multi-line string resumes with a non-ASCII "
          "character, which the TOML reader cannot take; end the line without the backslash, or "
          "begin the next one with an ASCII character",
          location_of(i));
    at_ = i;
  }

  // Line and column (in characters) of byte i.
  SourceLocation location_of(std::size_t i) const {
    int line = 1, column = 1;
    for (std::size_t k = 0; k < i; ++k) {
      const unsigned char b = static_cast<unsigned char>(text_[k]);
      if (b == '\n') {
        ++line;
        column = 1;
      } else if ((b & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
        ++column;
      }
    }
    return SourceLocation{path_, line, column};
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t at_ = 0;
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
  TomlAssumptionChecker(text, path).run();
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
    const char* kind = S_ISFIFO(st.st_mode)   ? "a FIFO (named pipe)"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw Error(std::string("is ") + kind +
                    ", not a regular file; a scene must be a file of at most " +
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
