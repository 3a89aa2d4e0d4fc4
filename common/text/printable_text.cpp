#include "common/text/printable_text.h"

namespace isotrace {
namespace {

void append_hex_byte(std::string& out, unsigned char b) {
  static const char kHex[] = "0123456789ABCDEF";
  out += "\\x";
  out += kHex[b >> 4];
  out += kHex[b & 15];
}

}  // namespace

std::size_t utf8_character_length(std::string_view text, std::size_t at, unsigned* code_point) {
  const unsigned char b0 = static_cast<unsigned char>(text[at]);
  std::size_t length = 0;
  unsigned cp = 0, lowest = 0;
  if (b0 < 0x80) {
    length = 1, cp = b0;
  } else if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2, cp = b0 & 0x1Fu, lowest = 0x80;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3, cp = b0 & 0x0Fu, lowest = 0x800;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4, cp = b0 & 0x07u, lowest = 0x10000;
  } else {
    return 0;  // a continuation byte, or a lead byte no valid character starts with
  }
  if (at + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char b = static_cast<unsigned char>(text[at + k]);
    if ((b & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  if (cp < lowest || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  if (code_point) *code_point = cp;
  return length;
}

std::string printable_text(std::string_view text, bool keep_line_breaks) {
  std::string out;
  out.reserve(text.size());
  std::size_t at = 0;
  while (at < text.size()) {
    unsigned cp = 0;
    const std::size_t length = utf8_character_length(text, at, &cp);
    const bool control = cp < 0x20 || (cp >= 0x7F && cp < 0xA0);
    if (length == 0 || (control && !(keep_line_breaks && cp == '\n'))) {
      // An invalid sequence is escaped one byte at a time, so that what follows a stray byte
      // is read afresh; a control character is one byte below U+0080, two above.
      const std::size_t bytes = length == 0 ? 1 : length;
      for (std::size_t k = 0; k < bytes; ++k)
        append_hex_byte(out, static_cast<unsigned char>(text[at + k]));
      at += bytes;
      continue;
    }
    out.append(text.substr(at, length));
    at += length;
  }
  return out;
}

}  // namespace isotrace
