// Per-pixel difference maps of two Frames: what heatmaps draw and a viewer can overlay.
// The figures of FrameDiff are summaries of these same quantities.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image/frame.h"

namespace isotrace {

enum class HitAgreement : uint8_t { both_miss, both_hit, only_a, only_b };

struct DiffMaps {
  int width = 0, height = 0;
  std::vector<float> colour;       // max over R, G, B of the clamped error (clamped_colour_error)
  std::vector<float> abs_dz;       // |Z_a - Z_b| on common hits, NaN elsewhere
  std::vector<HitAgreement> hits;  // both_miss throughout when !has_hits
  bool has_hits = true;            // false for frames without Z (--channels display)
};

// Same preconditions as diff_frames (isotrace::Error otherwise).
DiffMaps diff_maps(const Frame& a, const Frame& b);

}  // namespace isotrace
