#include "compare/harness/counted_work.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "common/error.h"
#include "common/image/frame_channels.h"

namespace isotrace {
namespace {

// The counting rules. An operation is what the fast hardware form of it costs, so that the
// floor stays a floor whatever the math mode: a multiply-add may fuse into one FMA, which the
// FP32 peak already counts as two operations; a division is a reciprocal on the SFU and a
// multiply; a square root is the SFU's reciprocal square root (precise mode adds Newton steps
// on the FP32 lanes, not counted); every transcendental is one SFU result and one multiply
// (__sinf, __expf: a scale, then MUFU; pow is two SFU results in fact, counted as one), except
// that the sin and cos of one argument (one sincos, OpCounts::sincos_pairs) share their scale:
// the pair is two SFU results and one multiply, not two and two. What
// runs on neither pipe (comparisons, selects, integer work, loads) is not counted.
constexpr OpTally kAddMul{1, 0};
constexpr OpTally kDivide{1, 1};
constexpr OpTally kSqrt{0, 1};
constexpr OpTally kTranscendental{1, 1};
constexpr OpTally kOther{1, 0};
constexpr OpTally kSharedScale{1, 0};  // taken back once per sin/cos pair of one argument

// The marching core's own arithmetic (common/march/), counted by hand from the code as written
// along the way a ray takes: a vector dot is 3 multiplies and 2 adds; normalize is a dot, a
// square root, a reciprocal (division) and 3 multiplies: 9 FP32 and 2 SFU.
//
// primary_ray (camera.h): sx = (2 (i + 0.5) / w - 1) tan w / h, 7 FP32 and 2 divisions' SFU;
// sy = (1 - 2 (j + 0.5) / h) tan, 5 and 1; forward + sx right + sy up, 12; normalize, 9 and 2.
constexpr OpTally kPrimaryRay{33, 5};
// The point on the ray at t (along: o + t d), before every evaluation of f.
constexpr OpTally kPointOnRay{6, 0};
// sphere_roots (geometry.h) as far as every ray runs it, to the discriminant test that a miss
// leaves at: oc = o - c (3), b = dot(oc, d) (5), perp = oc - b d (6), r^2 - dot(perp, perp)
// (7). Both a bounding sphere (clip_sphere) and a closed-form sphere surface start so.
constexpr OpTally kSphereTest{21, 0};
// clip_box: per slab a reciprocal (1 FP32, 1 SFU), two differences times it (4), and the
// min/max of the span (4); three slabs.
constexpr OpTally kBoxClip{27, 3};
// intersect_plane: dot(n, d), and a parallel ray leaves there.
constexpr OpTally kPlaneTest{5, 0};
// The normal of a hit (surface_normal): an implicit surface's gradient program and normalize;
// a sphere's p - c (3) and normalize; a plane's is stored. The hit point first (along, 6).
constexpr OpTally kNormalizeVector{9, 2};
constexpr OpTally kSphereNormal{12, 2};
// face_forward's dot (5); shade_hit's ambient x colour (3) and v = -dir (3).
constexpr OpTally kShadeStart{11, 0};
// One lit light (shade_hit and blinn_phong, shade.h): to_light (3); its length (5, 1 SFU);
// l = to_light (1 / dist) (4, 1); dot(n, l) (5); then blinn_phong: dot(n, l) again (5),
// h = normalize(l + v) (12, 2), dot(n, h) and the max (6), pow (1, 1), specular (1), diffuse
// (1 + 3), diffuse + specular (3), times the light's colour (3), added to the colour (3).
constexpr OpTally kLitLight{55, 5};

OpTally scale(const OpTally& t, double n) {
  return {t.fp32 * n, t.sfu * n};
}

// The cheapest of a set of costs, or nothing when the set is empty.
struct Cheapest {
  bool any = false;
  OpTally best;
  void offer(const OpTally& t) {
    // FP32 and SFU run side by side; "cheapest" compares their sum, which is what a scene of
    // several surfaces differs in (their f), and exact for a scene of one.
    if (!any || t.fp32 + t.sfu < best.fp32 + best.sfu) best = t;
    any = true;
  }
};

}  // namespace

OpTally operator*(double n, const OpTally& t) {
  return scale(t, n);
}

OpTally ops_of(const expr::OpCounts& c) {
  OpTally t;
  t += scale(kAddMul, c.add_mul);
  t += scale(kDivide, c.div);
  t += scale(kSqrt, c.sqrt);
  t += scale(kTranscendental, c.transcendental);
  t += scale(kOther, c.other);
  t += scale(kSharedScale, -c.sincos_pairs);
  return t;
}

WarpTile warp_tile_of_block(int block_width) {
  const int width = std::clamp(block_width, 1, kWarpLanes);
  return {width, std::max(1, kWarpLanes / width)};
}

double FrameWork::lane_efficiency() const {
  if (!(lockstep_evaluations > 0)) return std::numeric_limits<double>::quiet_NaN();
  return evaluations / lockstep_evaluations;
}

double frame_bytes_written(const Frame& frame, ChannelSet channels) {
  // What every path writes for the set (channel_set.cpp): 48, 4 or 4 bytes a pixel.
  return double(frame.pixel_count()) * bytes_per_pixel(channels);
}

namespace {

// The frame cut into warps of `tile`: per warp its busiest lane's evaluations (and, with a
// counting frame, its busiest lane's samples and other evaluations, each apart: a warp issues
// the samples of its lanes together and their refinements together) and whether any lane hit,
// each counted for all 32 lanes.
void add_lockstep(FrameWork& w, const Frame& frame, const Frame* samples, WarpTile tile) {
  w.tile = tile;
  for (int y0 = 0; y0 < frame.height; y0 += tile.height)
    for (int x0 = 0; x0 < frame.width; x0 += tile.width) {
      std::uint32_t most = 0, most_samples = 0, most_others = 0;
      bool hit = false;
      for (int y = y0; y < std::min(y0 + tile.height, frame.height); ++y)
        for (int x = x0; x < std::min(x0 + tile.width, frame.width); ++x) {
          const size_t k = size_t(y) * size_t(frame.width) + size_t(x);
          most = std::max(most, frame.steps[k]);
          if (samples) {
            most_samples = std::max(most_samples, samples->steps[k]);
            most_others = std::max(most_others, frame.steps[k] - samples->steps[k]);
          }
          hit = hit || frame.hit(k);
        }
      w.warp_lanes += kWarpLanes;
      w.lockstep_evaluations += double(kWarpLanes) * double(most);
      w.lockstep_samples += double(kWarpLanes) * double(most_samples);
      w.lockstep_others += double(kWarpLanes) * double(samples ? most_others : most);
      if (hit) w.lockstep_hits += kWarpLanes;
    }
}

// Whether `samples` is a counting frame of `counted`: its size, its steps the samples, none
// more than the evaluations of its pixel. An isotrace::Error saying what does not match.
void check_counting_frame(const Frame& counted, const Frame& samples) {
  if (!samples.counts_samples())
    throw Error("the counting frame's steps are not its samples (metadata " +
                std::string(kStepsKey) + " = " + kStepsOfSamples + " expected)");
  if (samples.width != counted.width || samples.height != counted.height || !samples.has_counts())
    throw Error("the counting frame is " + std::to_string(samples.width) + "x" +
                std::to_string(samples.height) + (samples.has_counts() ? "" : " without steps") +
                ", the counted one " + std::to_string(counted.width) + "x" +
                std::to_string(counted.height));
  for (size_t k = 0; k < counted.pixel_count(); ++k)
    if (samples.steps[k] > counted.steps[k])
      throw Error("the counting frame has " + std::to_string(samples.steps[k]) +
                  " samples at pixel (" + std::to_string(k % size_t(counted.width)) + ", " +
                  std::to_string(k / size_t(counted.width)) + "), where the counted frame has " +
                  std::to_string(counted.steps[k]) +
                  " evaluations: not a frame of the same path and plan");
}

}  // namespace

FrameWork count_frame_work(const Plan& plan, const Frame& frame, ChannelSet channels, WarpTile tile,
                           const Frame* samples) {
  if (!frame.has_counts() || !frame.has_depth())
    throw Error("counting a frame's work needs its steps and Z: a frame of --channels " +
                std::string(name_of(channel_set_of(frame))) +
                " has not both (count from a full frame of the same path)");
  if (samples) check_counting_frame(frame, *samples);
  FrameWork w;
  w.pixels = double(frame.pixel_count());
  for (std::uint32_t s : frame.steps) w.evaluations += double(s);
  if (samples) {
    w.samples = 0;
    for (std::uint32_t s : samples->steps) w.samples += double(s);
  }
  for (size_t k = 0; k < frame.pixel_count(); ++k) w.hits += frame.hit(k) ? 1 : 0;

  // Evaluations are not told apart by surface: each is counted at the cheapest implicit
  // surface's program. A sample runs the program the test samples with (f_dfdt for a test
  // that reads the slope); every other evaluation is counted at f (a refiner's f_dfdt, an
  // interval or affine extension costs more, so this stays a floor).
  const bool samples_df_dt = plan.samples_df_dt();
  Cheapest evaluation, sample, normal;
  w.per_pixel = kPrimaryRay;
  for (const PlannedSurface& s : plan.surfaces) {
    switch (s.surface.kind) {
      case Surface::Kind::implicit: {
        const OpTally f = ops_of(s.code.f.op_counts());
        evaluation.offer(OpTally{kPointOnRay.fp32 + f.fp32, kPointOnRay.sfu + f.sfu});
        const OpTally g = samples_df_dt ? ops_of(s.code.f_dfdt.op_counts()) : f;
        sample.offer(OpTally{kPointOnRay.fp32 + g.fp32, kPointOnRay.sfu + g.sfu});
        OpTally n = ops_of(s.code.grad.op_counts());
        n += kNormalizeVector;
        normal.offer(n);
        w.per_pixel += s.surface.bounds.kind == Bounds::Kind::box ? kBoxClip : kSphereTest;
        break;
      }
      case Surface::Kind::sphere:
        normal.offer(kSphereNormal);
        w.per_pixel += kSphereTest;
        break;
      case Surface::Kind::plane:
        normal.offer(OpTally{});
        w.per_pixel += kPlaneTest;
        break;
    }
  }
  w.per_evaluation = evaluation.best;
  w.per_sample = samples ? sample.best : evaluation.best;
  w.per_hit = kPointOnRay;
  w.per_hit += normal.best;
  w.per_hit += kShadeStart;
  w.per_hit += scale(kLitLight, double(plan.lights.size()));

  const double counted_samples = samples ? w.samples : 0.0;
  w.total = scale(w.per_pixel, w.pixels);
  w.total += scale(w.per_sample, counted_samples);
  w.total += scale(w.per_evaluation, w.evaluations - counted_samples);
  w.total += scale(w.per_hit, w.hits);
  add_lockstep(w, frame, samples, tile);
  w.lockstep_total = scale(w.per_pixel, w.warp_lanes);
  w.lockstep_total += scale(w.per_sample, w.lockstep_samples);
  w.lockstep_total += scale(w.per_evaluation, w.lockstep_others);
  w.lockstep_total += scale(w.per_hit, w.lockstep_hits);
  w.channels = channels;
  w.bytes_written = frame_bytes_written(frame, channels);
  return w;
}

namespace {

// The largest of the FP32, SFU and bytes floors, and which one it is.
std::pair<double, std::string> binding_floor(double fp32_ms, double sfu_ms, double bytes_ms) {
  std::pair<double, std::string> f{bytes_ms, "bytes"};
  if (fp32_ms > f.first) f = {fp32_ms, "fp32"};
  if (sfu_ms > f.first) f = {sfu_ms, "sfu"};
  return f;
}

double share(double floor_ms, double measured_ms) {
  if (!(std::isfinite(measured_ms) && measured_ms > 0))
    return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * floor_ms / measured_ms;
}

}  // namespace

WorkFloor floor_of(const FrameWork& work, const DevicePeaks& peaks) {
  WorkFloor f;
  f.fp32_ms = 1e3 * work.total.fp32 / peaks.fp32_ops_per_s();
  f.sfu_ms = 1e3 * work.total.sfu / peaks.sfu_ops_per_s();
  f.bytes_ms = 1e3 * work.bytes_written / peaks.bytes_per_s();
  std::tie(f.floor_ms, f.binds) = binding_floor(f.fp32_ms, f.sfu_ms, f.bytes_ms);
  std::tie(f.lockstep_ms, f.lockstep_binds) =
      binding_floor(1e3 * work.lockstep_total.fp32 / peaks.fp32_ops_per_s(),
                    1e3 * work.lockstep_total.sfu / peaks.sfu_ops_per_s(), f.bytes_ms);
  return f;
}

double percent_of_floor(const WorkFloor& floor, double measured_ms) {
  return share(floor.floor_ms, measured_ms);
}

double percent_of_lockstep_floor(const WorkFloor& floor, double measured_ms) {
  return share(floor.lockstep_ms, measured_ms);
}

}  // namespace isotrace
