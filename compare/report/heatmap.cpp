#include "compare/report/heatmap.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "common/image/png.h"
#include "compare/report/bitmap_font.h"
#include "compare/report/colormap.h"

namespace isotrace {

namespace {

constexpr Rgb8 kLegendBackground{24, 24, 24};
constexpr Rgb8 kLabelColour{232, 232, 232};
constexpr int kMargin = 4;  // around the bar
constexpr int kBarHeight = 10;
constexpr int kLabelScale = 2;  // 3x5 glyphs drawn 6x10
constexpr int kBarTop = kMargin;
constexpr int kLabelTop = kBarTop + kBarHeight + 3;

std::string label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// The map's rows, then the legend strip below them.
Rgb8Image with_legend_area(int width, int height) {
  if (width <= 0 || height <= 0) throw Error("heatmap of an empty picture");
  return Rgb8Image(width, height + kLegendHeight, kLegendBackground);
}

void fill_rect(Rgb8Image& image, int x0, int y0, int x1, int y1, Rgb8 c) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) image.set(x, y, c);
  }
}

}  // namespace

Rgb8Image heatmap(const std::vector<float>& values, int width, int height, HeatmapScale scale) {
  if (values.size() != size_t(width) * size_t(height)) {
    throw Error("heatmap values hold " + std::to_string(values.size()) + " numbers for " +
                std::to_string(width) + "x" + std::to_string(height) + " pixels");
  }
  if (!(scale.hi > scale.lo)) {
    scale.lo = 0;
    scale.hi = 0;
    for (float v : values) {
      if (std::isfinite(v) && v > scale.hi) scale.hi = v;
    }
  }
  const double span = scale.hi - scale.lo;
  auto at = [&](double v) { return span > 0 ? (v - scale.lo) / span : 0.0; };

  Rgb8Image image = with_legend_area(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const float v = values[size_t(j) * size_t(width) + size_t(i)];
      image.set(i, j, std::isnan(v) ? kNoValueColour : viridis(at(v)));
    }
  }
  const int bar_left = kMargin, bar_right = width - kMargin;
  for (int x = bar_left; x < bar_right; ++x) {
    const double t =
        bar_right - 1 > bar_left ? double(x - bar_left) / (bar_right - 1 - bar_left) : 0;
    fill_rect(image, x, height + kBarTop, x + 1, height + kBarTop + kBarHeight, viridis(t));
  }
  const std::string lo = label(scale.lo), hi = label(scale.hi);
  draw_text(image, bar_left, height + kLabelTop, lo, kLabelColour, kLabelScale);
  draw_text(image, bar_right - text_width(hi, kLabelScale), height + kLabelTop, hi, kLabelColour,
            kLabelScale);
  return image;
}

Rgb8Image colour_heatmap(const DiffMaps& maps, HeatmapScale scale) {
  return heatmap(maps.colour, maps.width, maps.height, scale);
}

Rgb8Image depth_heatmap(const DiffMaps& maps, HeatmapScale scale) {
  return heatmap(maps.abs_dz, maps.width, maps.height, scale);
}

Rgb8Image hit_mask_map(const DiffMaps& maps) {
  Rgb8Image image = with_legend_area(maps.width, maps.height);
  size_t counts[4] = {0, 0, 0, 0};
  for (int j = 0; j < maps.height; ++j) {
    for (int i = 0; i < maps.width; ++i) {
      if (!maps.has_hits) {  // no Z, so no hit mask: nothing to draw but "no value"
        image.set(i, j, kNoValueColour);
        continue;
      }
      const int cls = int(maps.hits[size_t(j) * size_t(maps.width) + size_t(i)]);
      ++counts[cls];
      image.set(i, j, kHitColours[cls]);
    }
  }
  // Four swatches, each labelled with how many pixels fall in its class.
  const int span = maps.width - 2 * kMargin;
  for (int cls = 0; cls < 4; ++cls) {
    const int x0 = kMargin + span * cls / 4, x1 = kMargin + span * (cls + 1) / 4 - 2;
    const int y0 = maps.height + kBarTop, y1 = y0 + kBarHeight;
    // A light outline keeps the near-black "both miss" swatch visible on the dark strip.
    fill_rect(image, x0, y0, x1, y1, kLabelColour);
    fill_rect(image, x0 + 1, y0 + 1, x1 - 1, y1 - 1, kHitColours[cls]);
    draw_text(image, x0, maps.height + kLabelTop, std::to_string(counts[cls]), kLabelColour,
              kLabelScale);
  }
  return image;
}

HeatmapFiles write_heatmaps(const Frame& a, const Frame& b, const std::string& prefix) {
  const DiffMaps maps = diff_maps(a, b);
  HeatmapFiles files{prefix + "-colour.png", prefix + "-depth.png", prefix + "-hitmask.png"};
  write_png_rgb8(colour_heatmap(maps), files.colour);
  write_png_rgb8(depth_heatmap(maps), files.depth);
  write_png_rgb8(hit_mask_map(maps), files.hit_mask);
  return files;
}

}  // namespace isotrace
