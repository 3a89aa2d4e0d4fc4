// report.json: every figure of a comparison, in a shape documented by its keys. Times are in
// milliseconds; "gpu_ms" and "wall_ms" are never mixed (docs/design.md "Timing").
#include <nlohmann/json.hpp>

#include "compare/harness/device_notes.h"
#include "compare/report/compare_report.h"
#include "compare/report/json_figures.h"

namespace isotrace {
namespace {

nlohmann::json json_run(const PathRun& r, const ReportFiles::Images& files) {
  const auto& metadata = r.result.frame.metadata;
  nlohmann::json accuracy = nlohmann::json::object();
  for (const auto& [key, value] : r.accuracy) accuracy[key] = json_number(value);
  return {
      {"label", r.label},
      {"path", r.path},
      {"device", r.device},
      {"driver", driver_of(metadata)},
      {"cuda_math", cuda_math_mode(metadata)},
      {"specialize", specialization_of(metadata)},
      {"metadata", metadata},
      {"frames", r.gpu_ms.n},
      {"gpu_ms", json_distribution(r.gpu_ms)},
      // Empty when the GPU time is the frame's cost; else why it is not (gpu_clock.h), and
      // every GPU-time ratio of this path is null with that reason.
      {"gpu_time_na", r.gpu_time_na},
      {"wall_ms", json_distribution(r.wall_ms)},
      {"samples", {{"gpu_ms", r.result.times.gpu_ms}, {"wall_ms", r.result.times.wall_ms}}},
      {"hit_pixels", r.hit_pixels},
      {"invalid_pixels", r.invalid_pixels},
      {"files", {{"exr", files.exr}, {"png", files.png}}},
      // Accuracy against the reference, by accuracy_fields() name; {} with
      // --no-accuracy.
      {"accuracy", accuracy},
  };
}

nlohmann::json json_pair(const Comparison& c, const PairComparison& p, const HeatmapFiles& f) {
  nlohmann::json j = {
      {"a", c.runs[p.a].label},
      {"b", c.runs[p.b].label},
      {"diff", json_diff(p.diff)},
      {"gpu_ratio", p.gpu_ratio ? json_ratio(*p.gpu_ratio) : nlohmann::json(nullptr)},
      {"wall_ratio", p.wall_ratio ? json_ratio(*p.wall_ratio) : nlohmann::json(nullptr)},
      {"cuda_math", pair_math_mode(c, p)},
      {"heatmaps", {{"colour", f.colour}, {"depth", f.depth}, {"hit_mask", f.hit_mask}}},
  };
  if (!p.ratio_note.empty()) j["ratio_note"] = p.ratio_note;
  if (!p.gpu_ratio_na.empty()) j["gpu_ratio_na"] = p.gpu_ratio_na;
  return j;
}

}  // namespace

std::string report_json(const Comparison& c, const ReportFiles& files, const std::string& date) {
  nlohmann::json runs = nlohmann::json::array();
  for (size_t i = 0; i < c.runs.size(); ++i) runs.push_back(json_run(c.runs[i], files.runs[i]));
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t i = 0; i < c.pairs.size(); ++i)
    pairs.push_back(json_pair(c, c.pairs[i], files.pairs[i]));
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPath& s : c.skipped)
    skipped.push_back({{"path", s.path}, {"reason", s.reason}, {"failed", s.failed}});

  const nlohmann::json j = {
      {"isotrace", json_build()},
      {"date", date},
      {"scene", {{"name", c.plan.scene_name}, {"path", c.plan.scene_path}}},
      {"options", c.plan.options()},
      {"request",
       {{"warmup", c.request.warmup},
        {"frames", c.request.frames},
        {"gl", c.path_options.gl},
        {"cuda_math", codegen::name_of(c.path_options.cuda_math)},
        {"cuda_libm", codegen::name_of(c.path_options.cuda_libm)},
        {"cuda_occupancy", c.path_options.cuda_occupancy},
        {"precision", codegen::name_of(c.path_options.precision)},
        {"no_cache", c.path_options.no_cache},
        {"arch", c.path_options.arch},
        {"specialize", codegen::name_of(c.path_options.specialize)},
        {"channels", name_of(c.path_options.channels)},
        {"gl_workgroup", c.path_options.gl_workgroup},
        {"cuda_block", c.path_options.cuda_block}}},
      {"paths", runs},
      {"pairs", pairs},
      {"unavailable", skipped},
      {"notes", comparison_notes(c)},
      {"figures",
       {{"frame_times", files.frame_times},
        {"wall_times", files.wall_times},
        {"markdown", files.markdown},
        {"html", files.html}}},
  };
  return j.dump(2) + "\n";
}

}  // namespace isotrace
