#include "compare/harness/frame_diff.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/image/frame_channels.h"
#include "common/image/frame_check.h"

namespace isotrace {

namespace {

constexpr double kDegreesPerRadian = 57.295779513082320876798;

// Running mean and max of absolute differences of one channel.
struct AbsAccumulator {
  double sum = 0, max = 0;
  size_t n = 0;
  void add(double d) {
    d = std::fabs(d);
    sum += d;
    max = std::max(max, d);
    ++n;
  }
  ChannelError result(const char* name) const { return {name, n, n ? sum / double(n) : 0.0, max}; }
};

void check_comparable(const Frame& a, const Frame& b) {
  check_frame_buffers(a, "frame a");
  check_frame_buffers(b, "frame b");
  if (a.width != b.width || a.height != b.height) {
    throw Error("frames differ in size: " + std::to_string(a.width) + "x" +
                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                std::to_string(b.height));
  }
  // A comparison of paths uses one channel set for all of them (docs/design.md "Channel
  // sets"): frames of two sets share no channel to compare fairly.
  const ChannelSet sa = channel_set_of(a), sb = channel_set_of(b);
  if (sa != sb)
    throw Error("frames of different channel sets (" + std::string(name_of(sa)) + " and " +
                    std::string(name_of(sb)) +
                    ") are not compared: render both with one --channels",
                {}, "--channels");
}

bool has_normals(const Frame& f) {
  return !f.nx.empty() && !f.ny.empty() && !f.nz.empty();
}

}  // namespace

double clamped_colour_error(float a, float b) {
  const bool na = std::isnan(a), nb = std::isnan(b);
  if (na || nb) return na && nb ? 0.0 : 1.0;
  return std::fabs(std::clamp(double(a), 0.0, 1.0) - std::clamp(double(b), 0.0, 1.0));
}

double normal_angle_deg(const float a[3], const float b[3]) {
  auto usable = [](const float v[3]) {
    const double len2 = double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2];
    return std::isfinite(len2) && len2 > 0.0;
  };
  const bool ua = usable(a), ub = usable(b);
  if (!ua || !ub) return ua == ub ? 0.0 : 180.0;
  const double cx = double(a[1]) * b[2] - double(a[2]) * b[1];
  const double cy = double(a[2]) * b[0] - double(a[0]) * b[2];
  const double cz = double(a[0]) * b[1] - double(a[1]) * b[0];
  const double dot = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * kDegreesPerRadian;
}

FrameDiff diff_frames(const Frame& a, const Frame& b, const DiffOptions& options) {
  check_comparable(a, b);
  FrameDiff d;
  d.width = a.width;
  d.height = a.height;
  d.pixels = a.pixel_count();
  d.options = options;
  d.channel_set = channel_set_of(a);

  // Only the channels the set carries are compared; an absent one gives no figure (zero
  // counts, no ChannelError), never zeros compared as if they were data.
  const bool colour = a.has_colour(), depth = a.has_depth();
  const bool normals = has_normals(a) && has_normals(b);
  const bool steps = !a.steps.empty() && !b.steps.empty();
  const bool invalid = !a.invalid.empty() && !b.invalid.empty();
  AbsAccumulator rgba_err[4], z_err, n_err[3], steps_err;
  double squares = 0;
  std::vector<double> dz, angles;

  for (size_t k = 0; k < d.pixels; ++k) {
    double worst = 0;
    for (int c = 0; c < 4 && colour; ++c)
      rgba_err[c].add(double(a.rgba[4 * k + c]) - b.rgba[4 * k + c]);
    for (int c = 0; c < 3 && colour; ++c) {
      const double e = clamped_colour_error(a.rgba[4 * k + c], b.rgba[4 * k + c]);
      squares += e * e;
      worst = std::max(worst, e);
    }
    d.rgb_max_abs = std::max(d.rgb_max_abs, worst);
    if (worst > options.colour_threshold) ++d.over_threshold;
    if (!depth) continue;
    if (steps) steps_err.add(double(a.steps[k]) - double(b.steps[k]));
    if (invalid && a.invalid[k] != b.invalid[k]) ++d.invalid_mismatches;

    const bool ha = a.hit(k), hb = b.hit(k);
    d.hits_a += ha;
    d.hits_b += hb;
    if (ha != hb) {
      ++(ha ? d.only_a : d.only_b);
      continue;
    }
    if (!ha) continue;
    ++d.common_hits;
    double e = double(a.z[k]) - double(b.z[k]);
    // Only -inf can get here non-finite (Frame::hit calls NaN and +inf misses); a broken
    // pixel should show as the largest error, not abort the whole comparison.
    if (!std::isfinite(e)) e = std::numeric_limits<float>::max();
    z_err.add(e);
    dz.push_back(std::fabs(e));
    if (normals) {
      const float na[3] = {a.nx[k], a.ny[k], a.nz[k]}, nb[3] = {b.nx[k], b.ny[k], b.nz[k]};
      for (int c = 0; c < 3; ++c) n_err[c].add(double(na[c]) - nb[c]);
      angles.push_back(normal_angle_deg(na, nb));
    }
  }

  const char* rgba_names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4 && colour; ++c) d.channels.push_back(rgba_err[c].result(rgba_names[c]));
  if (depth) d.channels.push_back(z_err.result("Z"));
  if (normals) {
    const char* n_names[3] = {"N.X", "N.Y", "N.Z"};
    for (int c = 0; c < 3; ++c) d.channels.push_back(n_err[c].result(n_names[c]));
  }
  if (steps) d.channels.push_back(steps_err.result("steps"));

  d.rgb_rmse = std::sqrt(squares / (3.0 * double(d.pixels)));
  d.psnr_db =
      d.rgb_rmse > 0 ? -20.0 * std::log10(d.rgb_rmse) : std::numeric_limits<double>::infinity();
  d.over_threshold_share = double(d.over_threshold) / double(d.pixels);
  d.hit_mismatches = d.only_a + d.only_b;
  d.hit_mismatch_share = double(d.hit_mismatches) / double(d.pixels);
  d.abs_dz = stats::summarize(dz);
  d.normal_angle_deg = stats::summarize(angles);
  return d;
}

}  // namespace isotrace
