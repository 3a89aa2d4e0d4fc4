// A rendered frame: the image and its auxiliary channels (docs/design.md "Images").
// Every path (cpu, glsl, glsl-compute, cuda, reference) fills the same Frame, top row first.
// A run of a channel set other than `full` (channel_set.h) leaves the channels the set lacks
// empty: absent, so that no consumer compares zeros it was never given.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/image/channel_set.h"
#include "common/image/image_limits.h"

namespace isotrace {

// A frame whose metadata holds kStepsKey = kStepsOfSamples counts in its steps channel the
// interval test's samples alone (f, or f with df/dt, at one point of a ray), not every
// evaluation: the counting frame the floor prices samples by (compare/harness/counted_work.h).
// Every path renders one when asked (PathOptions::count_samples_only); the march is the same.
inline constexpr const char* kStepsKey = "steps";
inline constexpr const char* kStepsOfSamples = "samples";

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;          // linear shaded colour, 4 floats a pixel
  std::vector<float> z;             // t of the first hit; +inf where none
  std::vector<float> nx, ny, nz;    // unit normal at the hit; 0 where none
  std::vector<uint32_t> steps;      // function evaluations spent on the pixel
  std::vector<uint32_t> invalid;    // roots on this ray that failed the validity check
  std::vector<uint32_t> uncertain;  // leaves a never-missing test kept without a sign change
  std::vector<uint32_t> splits;     // bracket-search splits spent on the pixel
  std::map<std::string, std::string> metadata;  // scene, path, every march option

  Frame() = default;
  Frame(int w, int h, ChannelSet set = ChannelSet::full) { resize(w, h, set); }

  // 0 x 0 is the empty frame; any other size must pass check_image_size (an isotrace::Error
  // otherwise, before anything is allocated). Allocates the set's channels and empties the
  // others.
  void resize(int w, int h, ChannelSet set = ChannelSet::full) {
    if (w != 0 || h != 0) check_image_size(w, h, {}, "frame");
    width = w;
    height = h;
    const size_t n = size_t(w) * size_t(h);
    const bool all = set == ChannelSet::full;
    const size_t colour = set == ChannelSet::depth ? 0 : n;
    const size_t depth = set == ChannelSet::display ? 0 : n;
    rgba.assign(4 * colour, 0.0f);
    z.assign(depth, std::numeric_limits<float>::infinity());
    nx.assign(all ? n : 0, 0.0f);
    ny.assign(all ? n : 0, 0.0f);
    nz.assign(all ? n : 0, 0.0f);
    steps.assign(all ? n : 0, 0);
    invalid.assign(all ? n : 0, 0);
    uncertain.assign(all ? n : 0, 0);
    splits.assign(all ? n : 0, 0);
  }

  bool has_colour() const { return !rgba.empty(); }
  bool has_depth() const { return !z.empty(); }  // Z, and with it the hit mask
  bool has_normals() const { return !nx.empty() && !ny.empty() && !nz.empty(); }
  bool has_counts() const { return !steps.empty(); }
  // Whether the steps count the samples alone (kStepsOfSamples): a counting frame.
  bool counts_samples() const {
    const auto it = metadata.find(kStepsKey);
    return it != metadata.end() && it->second == kStepsOfSamples;
  }

  size_t pixel_count() const { return size_t(width) * size_t(height); }
  size_t index(int i, int j) const { return size_t(j) * size_t(width) + size_t(i); }
  // Needs Z (has_depth): a display frame has no hit mask.
  bool hit(size_t k) const { return z[k] < std::numeric_limits<float>::infinity(); }
};

}  // namespace isotrace
