// Text from outside (a file name, an option's value, a key read from a file) as a message can
// show it. Every message passes through here on its way to the terminal (Error::format, the
// CLI's own parse errors), so a NUL, an escape sequence or half a UTF-8 character in an input
// never reaches the terminal as itself: a control character could move the cursor or retitle
// the window, a NUL cuts the line short in C-string consumers, and a stray UTF-8 byte turns
// the rest of the line into replacement characters.
#pragma once

#include <string>
#include <string_view>

namespace isotrace {

// Valid UTF-8 of printable characters is kept as it is (so "Brücke.toml" reads as written).
// Every other byte -- C0 controls, DEL, the C1 controls U+0080..U+009F, and bytes that do not
// form a valid UTF-8 character (stray continuation bytes, overlong forms, surrogates, values
// above U+10FFFF, a character cut short) -- is written as \xNN, each byte of it. With
// `keep_line_breaks`, '\n' is kept (for text of several lines, such as a help screen).
std::string printable_text(std::string_view text, bool keep_line_breaks = false);

// The length in bytes of the valid UTF-8 character at text[at], or 0 when the bytes there do
// not form one. The one UTF-8 decoder of messages; common/scene/scene_text.cpp checks whole
// files with its own, which also tracks lines and columns.
std::size_t utf8_character_length(std::string_view text, std::size_t at, unsigned* code_point);

}  // namespace isotrace
