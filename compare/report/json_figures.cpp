#include "compare/report/json_figures.h"

#include <cmath>

#include "compare/report/build_info.h"

namespace isotrace {

nlohmann::json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::json json_distribution(const stats::Distribution& d, bool with_histogram) {
  nlohmann::json j = {
      {"n", d.n},
      {"mean", json_number(d.mean)},
      {"std", json_number(d.std)},
      {"cv", json_number(d.cv)},
      {"min", json_number(d.min)},
      {"p25", json_number(d.p25)},
      {"p50", json_number(d.p50)},
      {"p75", json_number(d.p75)},
      {"p95", json_number(d.p95)},
      {"p99", json_number(d.p99)},
      {"max", json_number(d.max)},
      {"outliers", d.outliers},
      {"far_outliers", d.far_outliers},
  };
  if (with_histogram) {
    nlohmann::json edges = nlohmann::json::array();
    for (double e : d.histogram.edges) edges.push_back(json_number(e));
    j["histogram"] = {{"edges", edges}, {"counts", d.histogram.counts}};
  }
  return j;
}

nlohmann::json json_ratio(const stats::RatioEstimate& r) {
  return {{"ratio", json_number(r.ratio)}, {"lo", json_number(r.lo)},  {"hi", json_number(r.hi)},
          {"confidence", r.confidence},    {"resamples", r.resamples}, {"seed", r.seed}};
}

nlohmann::json json_diff(const FrameDiff& d) {
  nlohmann::json channels = nlohmann::json::array();
  for (const ChannelError& c : d.channels)
    channels.push_back({{"channel", c.channel},
                        {"pixels", c.pixels},
                        {"mean_abs", json_number(c.mean_abs)},
                        {"max_abs", json_number(c.max_abs)}});
  return {
      {"width", d.width},
      {"height", d.height},
      {"pixels", d.pixels},
      {"channel_set", name_of(d.channel_set)},
      {"colour_threshold", d.options.colour_threshold},
      {"rgb_rmse", json_number(d.rgb_rmse)},
      {"psnr_db", d.colour_identical() ? nlohmann::json("inf") : json_number(d.psnr_db)},
      {"rgb_max_abs", json_number(d.rgb_max_abs)},
      {"over_threshold", d.over_threshold},
      {"over_threshold_share", json_number(d.over_threshold_share)},
      {"hits_a", d.hits_a},
      {"hits_b", d.hits_b},
      {"common_hits", d.common_hits},
      {"only_a", d.only_a},
      {"only_b", d.only_b},
      {"hit_mismatches", d.hit_mismatches},
      {"hit_mismatch_share", json_number(d.hit_mismatch_share)},
      {"invalid_mismatches", d.invalid_mismatches},
      {"abs_dz", json_distribution(d.abs_dz, false)},
      {"normal_angle_deg", json_distribution(d.normal_angle_deg, false)},
      {"channels", channels},
  };
}

nlohmann::json json_build() {
  return {{"version", isotrace_version()}, {"git", isotrace_git_hash()}};
}

}  // namespace isotrace
