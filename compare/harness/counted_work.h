// The work one frame did, counted, and the floor it implies on a card (docs/design.md "Floors"):
// FP32 operations and special-function (SFU) operations from the op counts of the generated
// code times the evaluations the path reports it spent (Frame::steps), shading included, and
// the bytes the frame's channels occupy (those of its channel set, channel_set.h). The
// interval test's samples are priced at the program they run (f with df/dt for a test that
// reads the slope) when a counting frame says how many of the evaluations they were; every
// other evaluation at f's cost. A floor is the least time that work can take at the card's
// peak rates (device_peaks.h); the largest of the three binds, and a path's measured time is
// stated as the share of that floor it reaches.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "common/device/device_peaks.h"
#include "common/expr/program.h"
#include "common/image/frame.h"
#include "common/plan.h"

namespace isotrace {

struct OpTally {
  double fp32 = 0;  // add, subtract, multiply, negate, min, max, abs, floor, sign
  double sfu = 0;   // reciprocal (of a division), square root, sin, cos, exp, log, pow, ...
  OpTally& operator+=(const OpTally& o) {
    fp32 += o.fp32;
    sfu += o.sfu;
    return *this;
  }
};
OpTally operator*(double n, const OpTally& t);

// What one evaluation of a program costs under the counting rules of counted_work.cpp.
OpTally ops_of(const expr::OpCounts& counts);

// The pixels one warp holds. A GPU runs 32 lanes in lockstep, taken row after row (x fastest)
// from a block or work group `block_width` pixels wide: 8 x 8 blocks give warps of 8 x 4
// pixels, 16 x 8 work groups warps of 16 x 2. A warp issues a step while any of its lanes
// still steps, so it spends 32 x its busiest lane's evaluations. For a width that does not
// divide 32 the tile is the nearest rectangle (width, 32 / width): an approximation, since
// such a warp wraps onto a shifted row.
struct WarpTile {
  int width = 8, height = 4;
  std::string label() const { return std::to_string(width) + "x" + std::to_string(height); }
};
inline constexpr int kWarpLanes = 32;
WarpTile warp_tile_of_block(int block_width);

struct FrameWork {
  double pixels = 0;
  double evaluations = 0;  // the sum of Frame::steps
  // Of them, the interval test's samples (the sum of the counting frame's steps); NaN when no
  // counting frame was given, and every evaluation is priced at per_evaluation.
  double samples = std::numeric_limits<double>::quiet_NaN();
  double hits = 0;         // pixels with a finite Z
  OpTally per_pixel;       // primary ray and every surface's bounds or closed form
  OpTally per_evaluation;  // the point on the ray and f, at the cheapest implicit surface
  // The point on the ray and the program the test samples with (f, or f with df/dt), at the
  // cheapest implicit surface; per_evaluation when the samples are not counted.
  OpTally per_sample;
  OpTally per_hit;  // the normal and the shading, every light lit
  // pixels x per_pixel + samples x per_sample + (evaluations - samples) x per_evaluation +
  // hits x per_hit (samples taken as 0 when not counted)
  OpTally total;
  double bytes_written = 0;                // every channel of the run's channel set, once
  ChannelSet channels = ChannelSet::full;  // the set bytes_written counts
  // The same frame run in warps of `tile` (lockstep): every lane of a warp spends what its
  // busiest lane spends, evaluations and shading, and a warp past the image's edge holds idle
  // lanes. lockstep_total counts the work so, per lane; total / lockstep_total is the share of
  // the issued work that is counted work (divergence; docs/design.md "Floors").
  WarpTile tile;
  double warp_lanes = 0;            // 32 x the warps the frame's tiles make
  double lockstep_evaluations = 0;  // sum over warps of 32 x the most evaluations of a lane
  // Of the counted samples the same (32 x the most samples of a lane, per warp); 0 when not
  // counted. lockstep_total prices these at per_sample, and the most other evaluations of a
  // lane (steps less samples) at per_evaluation.
  double lockstep_samples = 0;
  double lockstep_others = 0;
  double lockstep_hits = 0;  // sum over warps with a hit of 32
  OpTally lockstep_total;
  // evaluations / lockstep_evaluations: 1 when every lane of each warp steps alike; NaN for a
  // frame without evaluations.
  double lane_efficiency() const;
  bool samples_counted() const { return std::isfinite(samples); }
  // samples / evaluations; NaN when the samples were not counted or nothing was evaluated.
  double sample_share() const {
    return samples_counted() && evaluations > 0 ? samples / evaluations
                                                : std::numeric_limits<double>::quiet_NaN();
  }
};

// The counted work of a frame of `plan` written in channel set `channels`. The op counts come
// from `counted`, a frame that carries the counters and Z (a full frame of the same path and
// plan: a display or depth frame writes neither, so the bench renders one full frame apart);
// the bytes are the set's. `samples`, when given, is the counting frame of the same path and
// plan (Frame's kStepsOfSamples): its steps say how many of each pixel's evaluations were
// samples. An isotrace::Error when `counted` lacks steps or Z, or `samples` is not a counting
// frame of `counted`'s size with at most its evaluations at every pixel.
FrameWork count_frame_work(const Plan& plan, const Frame& counted,
                           ChannelSet channels = ChannelSet::full, WarpTile tile = {},
                           const Frame* samples = nullptr);

// The bytes a frame of `frame`'s size writes in channel set `channels`, every channel of the
// set once: 48 a pixel (full), 4 (display: RGBA8), 4 (depth: Z, +inf for a miss).
double frame_bytes_written(const Frame& frame, ChannelSet channels = ChannelSet::full);

struct WorkFloor {
  double fp32_ms = 0, sfu_ms = 0, bytes_ms = 0;
  double floor_ms = 0;  // the largest of the three
  std::string binds;    // "fp32", "sfu" or "bytes": which one floor_ms is
  // The floor of FrameWork::lockstep_total (and the same bytes): what the frame's arithmetic
  // costs when its warps diverge as the counted frame says. floor_ms <= lockstep_ms.
  double lockstep_ms = 0;
  std::string lockstep_binds;
};

WorkFloor floor_of(const FrameWork& work, const DevicePeaks& peaks);

// 100 x floor / measured: the share of the floor a frame of `measured_ms` reaches (100 % runs
// at the floor). NaN when the measure is not a positive finite time.
double percent_of_floor(const WorkFloor& floor, double measured_ms);
// The same share of WorkFloor::lockstep_ms.
double percent_of_lockstep_floor(const WorkFloor& floor, double measured_ms);

}  // namespace isotrace
