// The pieces every SVG figure of the reports is drawn with (svg_plot.cpp, svg_cdf.cpp): number
// text, escaping, the series colours, text placed in the figures' font, axis scales and ticks,
// and lines wrapped to a width. Internal to compare/report.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace isotrace::svg {

std::string num(double v);  // "%.4g": coordinates and tick labels
std::string escape(const std::string& s);
const char* colour(size_t i);  // Okabe-Ito, distinguishable for colour-blind readers

// <svg ...> with a white background, sized W x H.
void open(std::ostringstream& s, double W, double H);
// A <text> in the figures' font (text_extent.h), `anchor` start|middle|end.
void text(std::ostringstream& s, double x, double y, const std::string& t,
          const char* anchor = "start", double size = 12);

// A linear or log10 mapping of [lo, hi] onto [a, b] pixels.
struct Scale {
  double lo, hi, a, b;
  bool log;
  double operator()(double v) const;
};

// Widens [lo, hi] so that a degenerate or empty range still draws.
void pad_range(double& lo, double& hi, bool log);
// Widens [lo, hi] by 4% of its span (in log on a log axis) at the top, and at the bottom too
// unless `low_end` is false.
void widen(double& lo, double& hi, bool log, bool low_end);
// Tick values over [lo, hi]: on a linear axis, multiples of a round step (1, 2 or 5 x 10^k);
// on a log axis five evenly spaced in log; or, on a log axis over
// a factor of three or more, the round values 1, 2, 5 x 10^k inside it (1 x 10^k alone past
// four decades), which a reader can read figures off.
std::vector<double> ticks(double lo, double hi, bool log);

// `line` broken at spaces into lines no wider than `width` px at `size`; a word wider than
// that stays whole on its own line (the caller widens the canvas to the widest line).
std::vector<std::string> wrap(const std::string& line, double width, double size);

}  // namespace isotrace::svg
