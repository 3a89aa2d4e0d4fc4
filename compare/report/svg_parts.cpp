#include "compare/report/svg_parts.h"

#include <cmath>
#include <cstdio>

#include "compare/report/text_extent.h"

namespace isotrace::svg {

namespace {
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                "#E69F00", "#56B4E9", "#F0E442", "#000000"};
}  // namespace

const char* colour(size_t i) {
  return kColours[i % (sizeof kColours / sizeof *kColours)];
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void open(std::ostringstream& s, double W, double H) {
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(W) << "\" height=\"" << num(H)
    << "\" viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n<rect width=\"100%\" "
    << "height=\"100%\" fill=\"white\"/>\n";
}

void text(std::ostringstream& s, double x, double y, const std::string& t, const char* anchor,
          double size) {
  s << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size)
    << "\" text-anchor=\"" << anchor << "\" font-family=\"" << kFigureFontFamily << "\">"
    << escape(t) << "</text>\n";
}

double Scale::operator()(double v) const {
  const double f = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                       : (v - lo) / (hi - lo);
  return a + f * (b - a);
}

void pad_range(double& lo, double& hi, bool log) {
  if (!(lo < hi)) {
    if (log) {
      lo = lo > 0 ? lo / 2 : 1e-6;
      hi = hi > 0 ? hi * 2 : 1;
    } else {
      const double d = lo == 0 ? 0.5 : 0.1 * std::fabs(lo);
      lo -= d;
      hi += d;
    }
  }
}

void widen(double& lo, double& hi, bool log, bool low_end) {
  if (log) {
    const double f = std::pow(hi / lo, 0.04);
    hi *= f;
    if (low_end) lo /= f;
  } else {
    const double d = 0.04 * (hi - lo);
    hi += d;
    if (low_end) lo -= d;
  }
}

std::vector<double> ticks(double lo, double hi, bool log) {
  std::vector<double> out;
  if (log && hi / lo >= 3) {
    const bool sparse = std::log10(hi / lo) > 4;
    for (int k = int(std::floor(std::log10(lo))); k <= int(std::ceil(std::log10(hi))); ++k)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, k);
        if ((m == 1.0 || !sparse) && v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
      }
    if (out.size() >= 2) return out;
    out.clear();
  }
  if (!log) {
    // Round values a reader can read figures off: a step of 1, 2 or 5 x 10^k, four to seven
    // ticks over the range.
    const double span = hi - lo;
    const double base = std::pow(10.0, std::floor(std::log10(span / 4)));
    double step = base;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (span / (m * base) <= 6) {
        step = m * base;
        break;
      }
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
      out.push_back(std::fabs(v) < 1e-9 * step ? 0.0 : v);
    if (out.size() >= 2) return out;
    out.clear();
  }
  for (int t = 0; t <= 4; ++t)
    out.push_back(log ? lo * std::pow(hi / lo, t / 4.0) : lo + (hi - lo) * t / 4);
  return out;
}

std::vector<std::string> wrap(const std::string& line, double width, double size) {
  std::vector<std::string> lines;
  std::string current;
  size_t i = 0;
  while (i < line.size()) {
    const size_t space = line.find(' ', i);
    const std::string word =
        line.substr(i, space == std::string::npos ? std::string::npos : space - i);
    i = space == std::string::npos ? line.size() : space + 1;
    const std::string joined = current.empty() ? word : current + " " + word;
    if (!current.empty() && text_width(joined, size) > width) {
      lines.push_back(current);
      current = word;
    } else {
      current = joined;
    }
  }
  if (!current.empty() || lines.empty()) lines.push_back(current);
  return lines;
}

}  // namespace isotrace::svg
