// Cells of the CSV files (bench, pareto). A spreadsheet evaluates a cell that starts with '=',
// '+', '-' or '@' as a formula, and a scene's name, a device or an error message in a bench
// slice is anyone's text: "=HYPERLINK(...)" in a scene name would run when the CSV is opened.
#pragma once

#include <string>

namespace isotrace {

// `s` as one field, RFC 4180: in double quotes, each one inside doubled, when it holds a comma,
// a double quote, CR or LF; else as it is.
std::string csv_field(const std::string& s);

// Text from outside for a text column: with a leading "'" when it starts with '=', '+', '-',
// '@', a tab or CR (OWASP's rule against CSV injection), so that a spreadsheet shows it rather
// than evaluating it. Only for text: a number the tool writes ("-0.5") must stay a number.
// The result still goes through csv_field.
std::string csv_text(const std::string& s);

}  // namespace isotrace
