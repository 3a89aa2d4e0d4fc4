// svg_curves: speed against error. The margins follow the text: the left one the widest tick
// label, the legend's column the longest series name, the canvas the title.
#include "compare/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "compare/report/svg_parts.h"
#include "compare/report/text_extent.h"

namespace isotrace {

using svg::num;

std::string svg_curves(const std::string& title, const std::vector<Curve>& curves,
                       const Axes& axes) {
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  auto usable = [](double v, bool log) { return std::isfinite(v) && (!log || v > 0); };
  const bool floor_zero = axes.log_x && axes.zero_floor_x;
  bool zeros = false;
  for (const auto& c : curves)
    for (size_t k = 0; k < c.x.size() && k < c.y.size(); ++k) {
      if (!usable(c.y[k], axes.log_y)) continue;
      if (floor_zero && c.x[k] == 0) {
        zeros = true;
        ylo = std::min(ylo, c.y[k]), yhi = std::max(yhi, c.y[k]);
      } else if (usable(c.x[k], axes.log_x)) {
        xlo = std::min(xlo, c.x[k]), xhi = std::max(xhi, c.x[k]);
        ylo = std::min(ylo, c.y[k]), yhi = std::max(yhi, c.y[k]);
      }
    }
  if (zeros && !std::isfinite(xlo)) xlo = xhi = 1;  // only zeros: any decade will do
  if (zeros) xlo /= 10;                             // the floor, where the zeros go
  if (!std::isfinite(xlo)) xlo = 1, xhi = 10;
  if (!std::isfinite(ylo)) ylo = 1, yhi = 10;
  svg::pad_range(xlo, xhi, axes.log_x);
  svg::pad_range(ylo, yhi, axes.log_y);
  // A margin, so that no point sits on the frame under its neighbour's label; the zeros' floor
  // stays the left end, where its tick is.
  svg::widen(xlo, xhi, axes.log_x, !zeros);
  svg::widen(ylo, yhi, axes.log_y, true);
  const std::vector<double> y_ticks = svg::ticks(ylo, yhi, axes.log_y);

  // The layout, from the text: y label, widest y tick, plot, legend column, then the title.
  const double tick_size = 11, label_size = 12, title_size = 15, legend_size = 12;
  double tick_w = 0;
  for (double v : y_ticks) tick_w = std::max(tick_w, text_width(num(v), tick_size));
  double legend_w = 0;
  for (const auto& c : curves) legend_w = std::max(legend_w, text_width(c.name, legend_size));
  const double plot_w = 470, top = 40, bottom = 50;
  // Taller when the legend's column needs it.
  const double H = std::max(480.0, top + 18.0 * double(curves.size()) + bottom);
  const double left = 8 + label_size + 10 + tick_w + 6;
  const double right = 12 + 12 + 6 + legend_w + 12;
  const double W = std::max(left + plot_w + right, text_width(title, title_size) + 20);
  const double plot_right = W - right;
  const svg::Scale x_scale{xlo, xhi, left, plot_right, axes.log_x};
  auto x = [&](double v) { return x_scale(zeros && v == 0 ? xlo : v); };
  auto x_usable = [&](double v) { return (zeros && v == 0) || usable(v, axes.log_x); };
  const svg::Scale y{ylo, yhi, H - bottom, top, axes.log_y};

  std::ostringstream s;
  svg::open(s, W, H);
  svg::text(s, W / 2, 22, title, "middle", title_size);
  s << "<rect x=\"" << num(left) << "\" y=\"" << top << "\" width=\"" << num(plot_right - left)
    << "\" height=\"" << H - bottom - top << "\" fill=\"none\" stroke=\"#888\"/>\n";
  if (zeros) svg::text(s, x(xlo), H - bottom + 16, "0", "middle", tick_size);
  for (double fx : svg::ticks(xlo, xhi, axes.log_x))
    // Off the zero's tick by at least a fifth of a decade, so that labels do not collide.
    if (!zeros || fx > xlo * 1.6)
      svg::text(s, x(fx), H - bottom + 16, num(fx), "middle", tick_size);
  for (double fy : y_ticks) svg::text(s, left - 6, y(fy) + 4, num(fy), "end", tick_size);
  svg::text(s, (left + plot_right) / 2, H - 10, axes.x_label, "middle", label_size);
  // The rotated y label shrinks when it is longer than the plot is high.
  const double y_label_size =
      std::min(label_size, label_size * (H - bottom - top) /
                               std::max(1.0, text_width(axes.y_label, label_size)));
  s << "<text transform=\"translate(" << num(8 + y_label_size) << "," << (top + H - bottom) / 2
    << ") rotate(-90)\" font-size=\"" << num(y_label_size)
    << "\" text-anchor=\"middle\" font-family=\"" << kFigureFontFamily << "\">"
    << svg::escape(axes.y_label) << "</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    std::string points;
    for (size_t k = 0; k < c.x.size() && k < c.y.size(); ++k) {
      if (!x_usable(c.x[k]) || !usable(c.y[k], axes.log_y)) continue;
      const double px = x(c.x[k]), py = y(c.y[k]);
      points += num(px) + "," + num(py) + " ";
      s << "<circle cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"3.5\" fill=\""
        << svg::colour(i) << "\"/>\n";
      if (k < c.labels.size()) {
        // Right of the point, or left of it where the label would leave the plot.
        const bool fits = px + 5 + text_width(c.labels[k], 9) <= plot_right;
        svg::text(s, fits ? px + 5 : px - 5, py - 5, c.labels[k], fits ? "start" : "end", 9);
      }
    }
    s << "<polyline points=\"" << points << "\" fill=\"none\" stroke=\"" << svg::colour(i)
      << "\" stroke-width=\"1.5\"/>\n";
    s << "<rect x=\"" << num(plot_right + 12) << "\" y=\"" << top + 18 * i << "\" width=\"12\" "
      << "height=\"12\" fill=\"" << svg::colour(i) << "\"/>\n";
    svg::text(s, plot_right + 30, top + 18 * i + 10, c.name, "start", legend_size);
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace isotrace
