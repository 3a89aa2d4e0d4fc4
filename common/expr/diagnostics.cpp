// Errors that show where in the expression the problem is.
#include <algorithm>
#include <string>

#include "common/expr/ast.h"
#include "common/expr/text.h"

namespace isotrace::expr {

namespace {

// Characters of the expression shown on either side of the column in a long line.
constexpr std::size_t kContext = 60;

}  // namespace

Error expression_error(std::string_view what, std::string_view text, int offset,
                       const SourceLocation& where) {
  const std::size_t at = std::min(text.size(), static_cast<std::size_t>(std::max(0, offset)));
  // Text from a multi-line TOML string: show only the line with the problem.
  std::size_t line_start = 0;
  int newlines = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      line_start = i + 1;
      ++newlines;
    }
  }
  std::size_t line_end = text.find('\n', line_start);
  if (line_end == std::string_view::npos) line_end = text.size();
  // A long line (a generated sum of thousands of terms) is shown as a window around the column,
  // so that the message stays a few lines long whatever the expression.
  std::size_t shown_start = line_start, shown_end = line_end;
  if (line_end - line_start > 2 * kContext) {
    shown_start = at - line_start > kContext ? at - kContext : line_start;
    shown_end = std::min(line_end, shown_start + 2 * kContext);
  }
  const std::string before = shown_start > line_start ? "..." : "";
  const std::string after = shown_end < line_end ? "..." : "";
  std::string line =
      before + std::string(text.substr(shown_start, shown_end - shown_start)) + after;
  for (char& c : line)
    if (c == '\t' || c == '\r') c = ' ';  // one column each, so the caret stays aligned

  const std::string caret = std::string(before.size() + (at - shown_start), ' ') + '^';
  std::string message = cat({what, "\n  ", line, "\n  ", caret});

  SourceLocation loc = where;
  const int column_in_line = static_cast<int>(at - line_start);
  if (newlines == 0) {
    loc.column = where.column > 0 ? where.column + column_in_line : column_in_line + 1;
  } else {
    loc.column = column_in_line + 1;
    if (loc.line > 0) loc.line += newlines;
  }
  return Error(std::move(message), std::move(loc));
}

}  // namespace isotrace::expr
