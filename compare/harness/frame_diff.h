// How far apart two Frames are: the figures every report, CI threshold and golden test reads
// The library does the work; `isotrace compare` and the tests call it.
//
// Colour figures (RMSE, PSNR, max, share over threshold) use the linear colour clamped to
// [0, 1], the range a display shows, so a highlight of 3.0 against 1.5 is not an error.
// Depth and normal figures are taken on the pixels both frames hit ("common hits"): a pixel
// one frame hits and the other misses is counted once, as a hit-mask mismatch.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/image/frame.h"
#include "common/stats/distribution.h"

namespace isotrace {

struct DiffOptions {
  // A pixel "differs" when one of its clamped R, G, B differs by more than this. 0.01 in
  // linear light is about 2.5 codes of 8-bit sRGB at mid grey: visible side by side.
  double colour_threshold = 0.01;
};

// Absolute difference of one channel on the raw (unclamped) values.
struct ChannelError {
  std::string channel;  // "R" "G" "B" "A" over all pixels; "Z" "N.X" "N.Y" "N.Z" over common
                        // hits; "steps" over all pixels (evaluation counts, not an error)
  size_t pixels = 0;    // pixels compared
  double mean_abs = 0;
  double max_abs = 0;
};

struct FrameDiff {
  int width = 0, height = 0;
  size_t pixels = 0;
  DiffOptions options;

  // The channel set both frames were written in (one set for all paths of a comparison): the
  // colour figures are zero and unmeasured under depth, the hit, Z and normal figures under
  // display; `channels` lists only what was measured.
  ChannelSet channel_set = ChannelSet::full;
  std::vector<ChannelError> channels;  // in the order named above; colour, Z/normals/steps
                                       // only when both frames carry them

  // Clamped linear RGB, all pixels, all three channels.
  double rgb_rmse = 0;
  double psnr_db = 0;  // 20 log10(1 / rmse): +inf when the colour is identical; check
                       // colour_identical() before printing (JSON has no infinity)
  double rgb_max_abs = 0;
  size_t over_threshold = 0;  // pixels with some channel over options.colour_threshold
  double over_threshold_share = 0;

  // Hit mask: a pixel is a hit where Z is finite (Frame::hit).
  size_t hits_a = 0, hits_b = 0, common_hits = 0;
  size_t only_a = 0, only_b = 0;  // hit_mismatches = only_a + only_b
  size_t hit_mismatches = 0;
  double hit_mismatch_share = 0;  // of all pixels

  // Pixels whose count of invalid roots differs (0 when a frame has no invalid channel).
  size_t invalid_mismatches = 0;

  stats::Distribution abs_dz;            // |Z_a - Z_b| on common hits (n = 0 when none)
  stats::Distribution normal_angle_deg;  // angle between the normals on common hits, degrees

  bool colour_identical() const { return rgb_rmse == 0.0; }
  // Whether the set carried the colour, and Z (with the hit mask and normals): the tables print
  // "n/a" for figures of a channel neither frame had, never a 0 that reads as agreement.
  bool has_colour() const { return channel_set != ChannelSet::depth; }
  bool has_depth() const { return channel_set != ChannelSet::display; }
};

// Throws isotrace::Error when the frames differ in size or channel set, or a buffer is
// inconsistent (common/image/frame_check.h).
FrameDiff diff_frames(const Frame& a, const Frame& b, const DiffOptions& options = {});

// The error of one clamped colour channel. NaN is a broken pixel: it counts as the largest
// possible error against a number, and as no error against another NaN.
double clamped_colour_error(float a, float b);

// The angle between two normals in degrees, by atan2(|a x b|, a . b), which stays accurate
// near 0 where acos(a . b) loses half its digits. A zero or non-finite normal on one side
// only is 180 degrees (worst), on both sides 0.
double normal_angle_deg(const float a[3], const float b[3]);

}  // namespace isotrace
