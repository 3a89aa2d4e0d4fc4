#include "compare/report/markdown_escape.h"

#include <cstdio>

#include "common/text/printable_text.h"

namespace isotrace {
namespace {

bool is_word(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// "&amp;", "&#x202E;": Markdown turns an entity into its character (a bidi override, say).
bool is_entity(std::string_view text, std::size_t at) {
  std::size_t end = at + 1;
  if (end < text.size() && text[end] == '#') ++end;
  const std::size_t name = end;
  while (end < text.size() && is_word(text[end])) ++end;
  return end > name && end < text.size() && text[end] == ';';
}

bool is_control(unsigned code) {
  return code < 0x20 || (code >= 0x7F && code < 0xA0);
}

// Bidi_Control in Unicode's property list, and the two separators that end a line.
bool is_invisible_layout(unsigned code) {
  return code == 0x061C || code == 0x200E || code == 0x200F || (code >= 0x2028 && code <= 0x202E) ||
         (code >= 0x2066 && code <= 0x2069);
}

// The length in bytes of the character at text[at] (1 for a byte that starts none), with
// `visible` set to what stands for it when it must not appear as itself, else left empty.
std::size_t visible_form(std::string_view text, std::size_t at, std::string& visible) {
  unsigned code = 0;
  const std::size_t length = utf8_character_length(text, at, &code);
  char buffer[12];
  if (length == 0 || is_control(code)) {
    // An invalid byte alone, so that what follows is read afresh; a control, each byte.
    const std::size_t bytes = length == 0 ? 1 : length;
    for (std::size_t k = 0; k < bytes; ++k) {
      std::snprintf(buffer, sizeof buffer, "\\x%02X", static_cast<unsigned char>(text[at + k]));
      visible += buffer;
    }
    return bytes;
  }
  if (is_invisible_layout(code)) {
    std::snprintf(buffer, sizeof buffer, "U+%04X", code);
    visible += buffer;
  }
  return length;
}

bool needs_backslash(std::string_view text, std::size_t at) {
  const char c = text[at];
  const char before = at > 0 ? text[at - 1] : '\0';
  const char after = at + 1 < text.size() ? text[at + 1] : '\0';
  switch (c) {
    case '\\':
    case '`':
    case '*':
    case '~':
    case '<':
    case '>':
      return true;
    case '_':
      return !(is_word(before) && is_word(after));
    case ']':
      return after == '(' || after == '[' || after == ':';
    case '!':
      return after == '[';
    case '&':
      return is_entity(text, at);
    // What starts a block at the start of a line: a heading, a list item, a rule ("---").
    // A negative number ("-0.5") starts none and stays as it is.
    case '#':
      return at == 0;
    case '+':
      return at == 0 && (after == ' ' || after == '\0');
    case '-':
      return at == 0 && (after == ' ' || after == '\0' || after == '-');
    case '.':
    case ')':
      return (after == ' ' || after == '\0') && at > 0 && at < 10 &&
             text.substr(0, at).find_first_not_of("0123456789") == std::string_view::npos;
    default:
      return false;
  }
}

}  // namespace

std::string markdown_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    std::string visible;
    const std::size_t length = visible_form(text, at, visible);
    if (!visible.empty()) {
      out += visible;
    } else {
      if (length == 1 && needs_backslash(text, at)) out += '\\';
      out.append(text.substr(at, length));
    }
    at += length;
  }
  return out;
}

std::string markdown_code(std::string_view text) {
  if (text.find('`') != std::string_view::npos) return markdown_text(text);
  // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "`" + s.
  std::string out = "`";
  out += visible_text(text);
  out += '`';
  return out;
}

std::string visible_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    std::string visible;
    const std::size_t length = visible_form(text, at, visible);
    out.append(visible.empty() ? text.substr(at, length) : std::string_view(visible));
    at += length;
  }
  return out;
}

}  // namespace isotrace
