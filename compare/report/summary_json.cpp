#include "compare/report/summary_json.h"

#include <filesystem>

#include "compare/report/json_figures.h"

namespace isotrace {
namespace {

nlohmann::json ratio_or_null(const std::optional<stats::RatioEstimate>& r) {
  return r ? json_ratio(*r) : nlohmann::json(nullptr);
}

nlohmann::json gpu_or_null(double v, const std::string& na) {
  return na.empty() ? json_number(v) : nlohmann::json(nullptr);
}

}  // namespace

std::string compare_summary_json(const Comparison& c, const std::string& dir,
                                 const ReportFiles& files) {
  const std::filesystem::path root(dir);
  nlohmann::json paths = nlohmann::json::array();
  for (const PathRun& r : c.runs) {
    nlohmann::json accuracy = nlohmann::json::object();
    for (const auto& [k, v] : r.accuracy) accuracy[k] = json_number(v);
    paths.push_back({{"label", r.label},
                     {"path", r.path},
                     {"device", r.device},
                     {"gpu_p50_ms", gpu_or_null(r.gpu_ms.p50, r.gpu_time_na)},
                     {"gpu_std_ms", gpu_or_null(r.gpu_ms.std, r.gpu_time_na)},
                     {"gpu_time_na", r.gpu_time_na},
                     {"wall_p50_ms", json_number(r.wall_ms.p50)},
                     {"accuracy", accuracy}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairComparison& p : c.pairs) {
    nlohmann::json j = {{"a", c.runs[p.a].label},
                        {"b", c.runs[p.b].label},
                        {"hit_mismatches", p.diff.hit_mismatches},
                        {"median_abs_dz", json_number(p.diff.abs_dz.p50)},
                        {"psnr_db", p.diff.colour_identical() ? nlohmann::json("inf")
                                                              : json_number(p.diff.psnr_db)},
                        {"gpu_ratio", ratio_or_null(p.gpu_ratio)},
                        {"wall_ratio", ratio_or_null(p.wall_ratio)}};
    if (!p.gpu_ratio_na.empty()) j["gpu_ratio_na"] = p.gpu_ratio_na;
    pairs.push_back(std::move(j));
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPath& s : c.skipped)
    skipped.push_back({{"path", s.path}, {"reason", s.reason}, {"failed", s.failed}});
  const nlohmann::json j = {
      {"scene", c.plan.scene_name},
      {"width", c.plan.image.width},
      {"height", c.plan.image.height},
      {"channels", name_of(c.path_options.channels)},  // the one set every path wrote
      {"files",
       {{"html", (root / files.html).string()},
        {"markdown", (root / files.markdown).string()},
        {"json", (root / files.json).string()}}},
      {"paths", paths},
      {"pairs", pairs},
      {"unavailable", skipped},
      {"notes", comparison_notes(c)},
  };
  return j.dump(2) + "\n";
}

std::string bench_summary_json(const BenchResult& result, const std::vector<std::string>& files) {
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchRow& r : result.rows) {
    nlohmann::json j = {{"scene", r.scene}, {"path", r.path},     {"device", r.device},
                        {"test", r.test},   {"refine", r.refine}, {"step", r.step},
                        {"width", r.width}, {"height", r.height}, {"channels", r.channels}};
    if (r.ok()) {
      j["gpu_p50_ms"] = gpu_or_null(r.gpu_ms.p50, r.gpu_time_na);
      j["wall_p50_ms"] = json_number(r.wall_ms.p50);
      j["fps_mean"] = json_number(r.fps_mean);
      if (!r.gpu_time_na.empty()) j["gpu_time_na"] = r.gpu_time_na;
    } else {
      j["error"] = r.error;
    }
    rows.push_back(std::move(j));
  }
  return nlohmann::json({{"files", files},
                         {"baseline", result.baseline},
                         {"baseline_from", result.baseline_from},
                         {"rows", rows}})
             .dump(2) +
         "\n";
}

std::string pareto_summary_json(const ParetoResult& result, const std::vector<std::string>& files) {
  nlohmann::json front = nlohmann::json::array();
  for (const ParetoSeries& s : result.series)
    for (const ParetoPoint& p : s.points)
      if (p.optimal)
        front.push_back({{"path", s.path},
                         {"test", s.test},
                         {"refine", s.refine},
                         {"step", p.step},
                         {"error", json_number(p.error)},
                         {"cost", json_number(p.cost)}});
  return nlohmann::json({{"scene", result.scene},
                         {"metric", result.metric.metric},
                         {"cost", cost_label(result.cost)},
                         {"files", files},
                         {"front", front}})
             .dump(2) +
         "\n";
}

}  // namespace isotrace
