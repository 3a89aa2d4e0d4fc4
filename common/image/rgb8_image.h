// An 8-bit RGB picture, top row first: what heatmaps and previews are drawn into before they
// are written as PNG. Frames hold linear float colour; this holds display-ready bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace isotrace {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // 3 bytes a pixel, rows top first, no padding

  Rgb8Image() = default;
  Rgb8Image(int w, int h, Rgb8 fill = {}) : width(w), height(h), pixels(size_t(w) * size_t(h) * 3) {
    for (size_t k = 0; k < pixels.size(); k += 3) {
      pixels[k] = fill.r;
      pixels[k + 1] = fill.g;
      pixels[k + 2] = fill.b;
    }
  }

  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  size_t offset(int i, int j) const { return 3 * (size_t(j) * size_t(width) + size_t(i)); }

  Rgb8 at(int i, int j) const {
    const size_t o = offset(i, j);
    return {pixels[o], pixels[o + 1], pixels[o + 2]};
  }
  // Writes outside the picture are dropped, so drawing code may clip by simply trying.
  void set(int i, int j, Rgb8 c) {
    if (!contains(i, j)) return;
    const size_t o = offset(i, j);
    pixels[o] = c.r;
    pixels[o + 1] = c.g;
    pixels[o + 2] = c.b;
  }
};

}  // namespace isotrace
