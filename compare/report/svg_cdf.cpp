// svg_time_cdf: frame times as distributions. An empirical CDF shows every frame of every path
// on one axis, with the median and the tail where a reader looks for them (y = 0.5 and 0.95),
// and survives times that differ a thousandfold between paths (a log axis), where histograms
// on a shared axis would squeeze all but the slowest path into one bin. Legends go under the
// plot, one entry per path, wrapped to the plot's width, so that a long device name makes the
// figure taller, never cut.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "compare/report/svg_parts.h"
#include "compare/report/svg_plot.h"
#include "compare/report/text_extent.h"

namespace isotrace {
namespace {

using svg::num;

double quantile(const std::vector<double>& sorted, double q) {
  // Linear between closest ranks, as common/stats computes every report's percentiles.
  const double h = q * double(sorted.size() - 1);
  const size_t k = size_t(h);
  return k + 1 < sorted.size() ? sorted[k] + (h - double(k)) * (sorted[k + 1] - sorted[k])
                               : sorted.back();
}

std::string ms_text(double v, const std::string& unit) {
  return num(v) + " " + unit;
}

}  // namespace

std::string svg_time_cdf(const std::string& title, const std::vector<TimeSeries>& series,
                         const std::string& x_label, const std::string& unit) {
  std::vector<std::vector<double>> sorted(series.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < series.size(); ++i) {
    if (!series[i].na.empty()) continue;
    for (double v : series[i].values)
      if (std::isfinite(v)) sorted[i].push_back(v);
    std::sort(sorted[i].begin(), sorted[i].end());
    if (!sorted[i].empty())
      lo = std::min(lo, sorted[i].front()), hi = std::max(hi, sorted[i].back());
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const bool log = lo > 0 && hi / lo > 10;
  svg::pad_range(lo, hi, log);
  svg::widen(lo, hi, log, true);
  if (!log && lo < 0 && lo > -0.5 * (hi - lo)) lo = std::max(lo, 0.0);  // times are not negative

  const double tick_size = 11, label_size = 12, title_size = 15, legend_size = 12;
  const double left = 8 + label_size + 10 + text_width("0.75", tick_size) + 6;
  const double plot_w = 600, plot_h = 300, top = 40;
  // Legend entries, wrapped to the plot's width: "cpu: median 12.3 ms, p95 13.1 ms, on DEVICE".
  std::vector<std::vector<std::string>> legend(series.size());
  double widest = plot_w;
  for (size_t i = 0; i < series.size(); ++i) {
    const TimeSeries& t = series[i];
    std::string entry = t.name + ": ";
    if (!t.na.empty())
      entry += "n/a. " + t.na + ".";
    else if (sorted[i].empty())
      entry += "no frames.";
    else
      entry += "median " + ms_text(quantile(sorted[i], 0.5), unit) + ", p95 " +
               ms_text(quantile(sorted[i], 0.95), unit) + ", " + std::to_string(sorted[i].size()) +
               " frames.";
    if (!t.device.empty()) entry += " Device: " + t.device + ".";
    legend[i] = svg::wrap(entry, plot_w - 24, legend_size);
    for (const std::string& line : legend[i])
      widest = std::max(widest, 24 + text_width(line, legend_size));
  }
  const double plot_right = left + plot_w;
  const double axis_text = top + plot_h + 16 + 4 + label_size + 12;  // ticks, then the axis label
  size_t legend_lines = 1;                                           // the marker key
  for (const auto& l : legend) legend_lines += l.size();
  const double line_h = 16;
  const double H = axis_text + 10 + line_h * double(legend_lines) + 8;
  const std::vector<double> x_ticks = svg::ticks(lo, hi, log);
  // How far a tick's label can reach past the plot's right end: half of it, at most.
  double tick_overhang = 0;
  for (double v : x_ticks)
    tick_overhang = std::max(tick_overhang, 0.5 * text_width(num(v), tick_size));
  const double guide_w = 4 + text_width("median", 10) + 6;
  const double W = std::max({left + widest + 16, plot_right + std::max(guide_w, tick_overhang + 4),
                             text_width(title, title_size) + 20});
  const svg::Scale x{lo, hi, left, plot_right, log};
  const svg::Scale y{0, 1, top + plot_h, top, false};

  std::ostringstream s;
  svg::open(s, W, H);
  svg::text(s, W / 2, 22, title, "middle", title_size);
  s << "<rect x=\"" << num(left) << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\""
    << plot_h << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (double q : {0.5, 0.95}) {
    s << "<line x1=\"" << num(left) << "\" x2=\"" << num(plot_right) << "\" y1=\"" << num(y(q))
      << "\" y2=\"" << num(y(q)) << "\" stroke=\"#bbb\" stroke-dasharray=\"4 3\"/>\n";
    // Named outside the plot, where no curve runs under the word.
    svg::text(s, plot_right + 4, y(q) + 3, q == 0.5 ? "median" : "p95", "start", 10);
  }
  for (double v : x_ticks) svg::text(s, x(v), top + plot_h + 16, num(v), "middle", tick_size);
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
    svg::text(s, left - 6, y(f) + 4, num(f), "end", tick_size);
  svg::text(s, (left + plot_right) / 2, top + plot_h + 16 + 4 + label_size + 4, x_label, "middle",
            label_size);
  s << "<text transform=\"translate(" << num(8 + label_size) << "," << num(top + plot_h / 2)
    << ") rotate(-90)\" font-size=\"" << label_size << "\" text-anchor=\"middle\" font-family=\""
    << kFigureFontFamily << "\">fraction of frames</text>\n";

  double ly = axis_text + 10 + 12;
  // The marker key, then one entry per path.
  s << "<circle cx=\"" << num(left + 6) << "\" cy=\"" << num(ly - 4)
    << "\" r=\"4\" fill=\"#444\"/>\n";
  svg::text(s, left + 14, ly, "median", "start", legend_size);
  const double key2 = left + 14 + text_width("median", legend_size) + 18;
  s << "<rect x=\"" << num(key2 - 4) << "\" y=\"" << num(ly - 8) << "\" width=\"8\" height=\"8\" "
    << "fill=\"#444\"/>\n";
  svg::text(s, key2 + 8, ly, "p95", "start", legend_size);
  ly += line_h;
  for (size_t i = 0; i < series.size(); ++i) {
    const std::vector<double>& v = sorted[i];
    if (!v.empty()) {
      // The step curve: the fraction of frames at or below t.
      std::ostringstream d;
      d << "M" << num(x(std::max(lo, v.front()))) << "," << num(y(0));
      for (size_t k = 0; k < v.size(); ++k)
        d << " H" << num(x(v[k])) << " V" << num(y(double(k + 1) / double(v.size())));
      s << "<path d=\"" << d.str() << "\" fill=\"none\" stroke=\"" << svg::colour(i)
        << "\" stroke-width=\"2\"/>\n";
      const double med = quantile(v, 0.5), p95 = quantile(v, 0.95);
      s << "<circle cx=\"" << num(x(med)) << "\" cy=\"" << num(y(0.5)) << "\" r=\"4.5\" fill=\""
        << svg::colour(i) << "\" stroke=\"white\"/>\n";
      s << "<rect x=\"" << num(x(p95) - 4.5) << "\" y=\"" << num(y(0.95) - 4.5)
        << "\" width=\"9\" height=\"9\" fill=\"" << svg::colour(i) << "\" stroke=\"white\"/>\n";
    }
    s << "<rect x=\"" << num(left) << "\" y=\"" << num(ly - 10) << "\" width=\"14\" height=\"10\" "
      << "fill=\"" << (v.empty() ? "none" : svg::colour(i)) << "\" stroke=\"" << svg::colour(i)
      << "\"/>\n";
    for (size_t k = 0; k < legend[i].size(); ++k) {
      svg::text(s, left + 24, ly, legend[i][k], "start", legend_size);
      ly += line_h;
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace isotrace
