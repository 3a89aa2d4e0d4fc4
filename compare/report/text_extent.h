// How wide a line of figure text is, so that the SVG figures can size their canvas to their
// labels and a test can prove that no label leaves it. Widths are DejaVu
// Sans's advance widths (the font the figures ask for first, and the Debian default sans-serif),
// read from DejaVuSans.ttf 2.37; a character outside ASCII counts as a full em, wider than any
// glyph of the text we print. The browser test of report.html checks the same extents with the
// font the browser really used.
#pragma once

#include <string_view>

namespace isotrace {

// The font-family every figure's text asks for: DejaVu Sans first, then the fonts with its
// metrics, then any sans-serif.
inline constexpr const char* kFigureFontFamily =
    "DejaVu Sans, Bitstream Vera Sans, Verdana, sans-serif";

// Advance width of `text` (UTF-8) at `font_size` px.
double text_width(std::string_view text, double font_size);

// The part of a line above and below the baseline, in px: DejaVu Sans's ascent and descent.
inline double text_ascent(double font_size) {
  return 0.93 * font_size;
}
inline double text_descent(double font_size) {
  return 0.24 * font_size;
}

}  // namespace isotrace
