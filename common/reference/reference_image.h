// What the certified reference says about each pixel's ray: the first root, no root, or
// "uncertain". Plain data, so that the accuracy metrics (compare/accuracy.h) can read it
// without the solver.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace isotrace {

enum class RootStatus : std::uint8_t {
  none,       // certified: no surface has a root on the ray (within its bounds)
  root,       // certified: the first root lies in [t_lo, t_hi]; nothing before it
  uncertain,  // no certificate either way before t_lo (budget spent, tangency, ...)
};

inline const char* name_of(RootStatus s) {
  switch (s) {
    case RootStatus::none:
      return "none";
    case RootStatus::root:
      return "root";
    case RootStatus::uncertain:
      return "uncertain";
  }
  return "?";
}

// One ray's answer.
struct RayRoot {
  RootStatus status = RootStatus::none;
  // root: the midpoint of the enclosure [t_lo, t_hi] of the first root.
  // uncertain: t_lo, where certainty ends (everything before it is certified root-free).
  // none: +inf.
  double t = std::numeric_limits<double>::infinity();
  double t_lo = std::numeric_limits<double>::infinity();
  double t_hi = std::numeric_limits<double>::infinity();
  int surface = -1;                       // which surface the root (or the doubt) belongs to
  std::array<double, 3> normal{0, 0, 0};  // unit gradient at the root (unflipped); 0 otherwise
  std::uint32_t evaluations = 0;          // interval evaluations spent on the ray
};

// The reference's picture: one RayRoot per pixel, top row first (like Frame).
struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<RayRoot> pixels;
  std::map<std::string, std::string> metadata;

  size_t pixel_count() const { return size_t(width) * size_t(height); }
  size_t index(int i, int j) const { return size_t(j) * size_t(width) + size_t(i); }
  size_t count(RootStatus s) const {
    size_t n = 0;
    for (const RayRoot& p : pixels) n += p.status == s;
    return n;
  }
};

}  // namespace isotrace
