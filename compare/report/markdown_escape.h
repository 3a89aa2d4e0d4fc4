// Text from outside (a scene's name, its file's name, its expressions, a field of a bench
// slice) as the reports' Markdown must carry it: as that text and never as markup. A name
// such as "![x](/etc/hostname)" would otherwise be a picture that report.html embeds, and an
// escape byte in a file name would reach the terminal of whoever prints report.md.
//
// Only what Markdown would read as markup is escaped, so that ordinary names ("torus",
// "three-spheres", "llvmpipe (LLVM 15.0.6, 256 bits)") print as they are.
#pragma once

#include <string>
#include <string_view>

namespace isotrace {

// `text` for running Markdown text (a heading, a paragraph, a table cell before MarkdownTable
// escapes its '|'). Backslash-escaped: '\', '`', '*', '~', '<', '>' everywhere; '_' at a word's
// edge (inside a word it is no emphasis); ']' before '(', '[' or ':' (which would make a link,
// a reference or a definition of one); '!' before '['; '&' that starts an entity ("&amp;");
// at the start, what would open a block were the text to start a line: '#', "- ", "+ ", "--",
// "1. ", "1) ".
// Control characters (C0, DEL, C1) and bytes that are not valid UTF-8 are written \xNN, each
// byte, as printable_text() writes them; the bidirectional controls (U+061C, U+200E, U+200F,
// U+202A..U+202E, U+2066..U+2069) and the line and paragraph separators (U+2028, U+2029) as
// "U+202E": invisible, they would reorder or break the text around them.
std::string markdown_text(std::string_view text);

// `text` as an inline code span (a file name): inside one nothing is markup, so only the
// control and bidirectional characters are made visible, as above. Text holding a backtick,
// which would end the span, is markdown_text() instead.
std::string markdown_code(std::string_view text);

// `text` with only the control and bidirectional characters made visible, as above: for text
// outside the Markdown that the XML escaping of its writer covers otherwise (a figure's title,
// the page's <title>). A control character is not even allowed in XML.
std::string visible_text(std::string_view text);

}  // namespace isotrace
