// A rendered frame: the image and its auxiliary channels (docs/design.md "Images").
// Every path (cpu, glsl, glsl-compute, cuda, reference) fills the same Frame, top row first.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/image/image_limits.h"

namespace isotrace {

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;            // linear shaded colour, 4 floats a pixel
  std::vector<float> z;               // t of the first hit; +inf where none
  std::vector<float> nx, ny, nz;      // unit normal at the hit; 0 where none
  std::vector<uint32_t> steps;        // function evaluations spent on the pixel
  std::vector<uint32_t> invalid;      // roots on this ray that failed the validity check
  std::vector<uint32_t> uncertain;    // leaves a never-missing test kept without a sign change
  std::vector<uint32_t> splits;       // bracket-search splits spent on the pixel
  std::map<std::string, std::string> metadata;  // scene, path, every march option

  Frame() = default;
  Frame(int w, int h) { resize(w, h); }

  // 0 x 0 is the empty frame; any other size must pass check_image_size (an isotrace::Error
  // otherwise, before anything is allocated).
  void resize(int w, int h) {
    if (w != 0 || h != 0) check_image_size(w, h, {}, "frame");
    width = w;
    height = h;
    const size_t n = size_t(w) * size_t(h);
    rgba.assign(4 * n, 0.0f);
    z.assign(n, std::numeric_limits<float>::infinity());
    nx.assign(n, 0.0f);
    ny.assign(n, 0.0f);
    nz.assign(n, 0.0f);
    steps.assign(n, 0);
    invalid.assign(n, 0);
    uncertain.assign(n, 0);
    splits.assign(n, 0);
  }

  size_t pixel_count() const { return size_t(width) * size_t(height); }
  size_t index(int i, int j) const { return size_t(j) * size_t(width) + size_t(i); }
  bool hit(size_t k) const { return z[k] < std::numeric_limits<float>::infinity(); }
};

}  // namespace isotrace
