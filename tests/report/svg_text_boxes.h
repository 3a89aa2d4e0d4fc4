// The boxes the text of a generated SVG figure takes, measured with the figures' own font
// metrics (compare/report/text_extent.h), so that a test can say which label leaves the canvas.
// Reads only what the figure writers print: <text x= y= font-size= text-anchor=> and the
// y label's transform="translate(X,Y) rotate(-90)".
#pragma once

#include <regex>
#include <string>
#include <vector>

#include "compare/report/text_extent.h"

namespace isotrace::testing {

struct TextBox {
  std::string text;
  double x0, y0, x1, y1;
};

struct SvgCanvas {
  double width = 0, height = 0;
  std::vector<TextBox> texts;
};

inline std::string unescape_xml(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string(from).size(), to);
  return s;
}

inline double attribute(const std::string& tag, const std::string& name, double fallback = 0) {
  const std::regex re("\\b" + name + "=\"([-0-9.e+]+)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? std::stod(m[1]) : fallback;
}

inline SvgCanvas measure_svg(const std::string& svg) {
  SvgCanvas c;
  std::smatch m;
  if (std::regex_search(svg, m, std::regex(R"(viewBox="0 0 ([0-9.e+]+) ([0-9.e+]+)\")")))
    c.width = std::stod(m[1]), c.height = std::stod(m[2]);
  const std::regex text_re(R"(<text([^>]*)>([^<]*)</text>)");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_re);
       it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1], body = unescape_xml((*it)[2]);
    const double size = attribute(tag, "font-size", 16);
    const double w = text_width(body, size);
    std::string anchor = "start";
    if (std::regex_search(tag, m, std::regex(R"(text-anchor="(\w+)\")"))) anchor = m[1];
    const double shift = anchor == "middle" ? w / 2 : anchor == "end" ? w : 0;
    TextBox b{body, 0, 0, 0, 0};
    if (std::regex_search(tag, m,
                          std::regex(R"(translate\(([-0-9.e+]+),([-0-9.e+]+)\) rotate\(-90\))"))) {
      // Rotated a quarter turn anticlockwise: the line runs upwards from (X, Y).
      const double x = std::stod(m[1]), y = std::stod(m[2]);
      b.x0 = x - text_ascent(size), b.x1 = x + text_descent(size);
      b.y0 = y - (w - shift), b.y1 = y + shift;
    } else {
      const double x = attribute(tag, "x"), y = attribute(tag, "y");
      b.x0 = x - shift, b.x1 = x - shift + w;
      b.y0 = y - text_ascent(size), b.y1 = y + text_descent(size);
    }
    c.texts.push_back(b);
  }
  return c;
}

// Every text box that is not wholly inside the canvas, one line each; empty when none.
inline std::string clipped_text(const std::string& svg) {
  const SvgCanvas c = measure_svg(svg);
  std::string out;
  if (c.width <= 0 || c.height <= 0) return "no viewBox";
  for (const TextBox& b : c.texts)
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > c.width || b.y1 > c.height)
      out += "\"" + b.text + "\" at [" + std::to_string(b.x0) + ", " + std::to_string(b.y0) +
             "] - [" + std::to_string(b.x1) + ", " + std::to_string(b.y1) + "] on a " +
             std::to_string(c.width) + " x " + std::to_string(c.height) + " canvas\n";
  return out;
}

}  // namespace isotrace::testing
