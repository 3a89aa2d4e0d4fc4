// Figures as generated SVG: no plotting dependency, so the installed binary alone writes every
// figure of a report, byte for byte the same for the same figures, readable in any browser and
// in report.md. Two kinds: frame-time distributions (an empirical CDF per path on one time
// axis, median and p95 marked) and x-y curves (speed against error: one polyline per series,
// optional log axes). Every canvas is sized to its text (text_extent.h), so that no label is
// cut at its edge, whatever the number of series or the length of a device's name.
#pragma once

#include <string>
#include <vector>

namespace isotrace {

struct TimeSeries {
  std::string name;            // the path's label: what the curve is called
  std::string device;          // said in the legend, after the median and p95
  std::vector<double> values;  // one per frame
  std::string na;              // non-empty: no curve; the legend says "n/a" and why
};

// Empirical CDFs of `series` on one time axis (log when the times span more than a factor of
// ten), the median and the p95 of each marked on its curve and given in its legend line.
// `x_label` names the axis with its unit.
std::string svg_time_cdf(const std::string& title, const std::vector<TimeSeries>& series,
                         const std::string& x_label, const std::string& unit);

struct Curve {
  std::string name;
  std::vector<double> x, y;
  std::vector<std::string> labels;  // one per point (e.g. the step), may be empty
};

struct Axes {
  std::string x_label, y_label;
  bool log_x = false, log_y = false;
  // With log_x: an x of exactly 0 (an error figure that is 0) is drawn at the axis' low end, a
  // decade below the smallest positive x, and that tick reads "0". Without it, such points are
  // left out, as any value a log axis cannot show.
  bool zero_floor_x = false;
};

std::string svg_curves(const std::string& title, const std::vector<Curve>& curves,
                       const Axes& axes);

}  // namespace isotrace
