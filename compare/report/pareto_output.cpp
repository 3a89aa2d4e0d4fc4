#include "compare/report/pareto_output.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "compare/report/build_info.h"
#include "compare/report/csv_cell.h"
#include "compare/report/html_page.h"
#include "compare/report/json_figures.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/number_text.h"
#include "compare/report/staged_folder.h"
#include "compare/report/svg_plot.h"
#include "compare/report/text_file.h"

namespace isotrace {
namespace {

double figure(const BenchRow& row, const std::string& field) {
  auto it = row.accuracy.find(field);
  return it == row.accuracy.end() ? std::nan("") : it->second;
}

std::string x_label(const ParetoResult& r) {
  std::string label = r.metric.label;
  if (!r.metric.count) return label + " (scene units)";
  double compared = std::nan("");
  for (const ParetoSeries& s : r.series)
    for (const ParetoPoint& p : s.points) compared = figure(r.bench.rows[p.row], "compared");
  return label + " (pixels of " + sig_cell(compared) + " certified)";
}

std::string device_of(const ParetoResult& r, const std::string& path) {
  for (const BenchRow& row : r.bench.rows)
    if (row.path == path) return row.device;
  return "";
}

}  // namespace

std::string pareto_svg(const ParetoResult& r) {
  std::vector<Curve> curves;
  std::vector<std::string> paths;
  bool positive_x = false;
  for (const ParetoSeries& s : r.series) {
    if (std::find(paths.begin(), paths.end(), s.machine()) == paths.end())
      paths.push_back(s.machine());
    Curve c{s.name(), {}, {}, {}};
    for (const ParetoPoint& p : s.points) {
      c.x.push_back(p.error);
      c.y.push_back(p.cost);
      // The step, starred where the point is on the front: a separate front line would hide
      // the curves it runs along.
      c.labels.push_back(sig(p.step) + (p.optimal ? "*" : ""));
      positive_x |= p.error > 0;
    }
    curves.push_back(std::move(c));
  }
  Axes axes{x_label(r), cost_label(r.cost), positive_x, true, true};
  // The scene's name is the user's: no control or bidi character reaches the figure.
  std::string title =
      visible_text(r.scene) + " " + std::to_string(r.width) + "x" + std::to_string(r.height);
  for (size_t i = 0; i < paths.size(); ++i) title += (i ? ", " : " on ") + paths[i];
  title += ": labels are the step, * on the Pareto front";
  return svg_curves(title, curves, axes);
}

std::string pareto_csv(const ParetoResult& r) {
  std::ostringstream csv;
  csv << "scene,path,precision,frame,test,refine,step,width,height,gpu_p50_ms,gpu_p95_ms,wall_p50_"
         "ms,"
         "evals_per_pixel,metric,error,pareto_optimal";
  for (const AccuracyFigure& f : accuracy_figures()) csv << "," << f.metric;
  csv << ",compared,reference_roots\n";
  for (const ParetoSeries& s : r.series)
    for (const ParetoPoint& p : s.points) {
      const BenchRow& row = r.bench.rows[p.row];
      // The texts quoted and kept from reading as formulas (csv_cell.h); numbers as written.
      auto text = [](const std::string& t) { return csv_field(csv_text(t)); };
      csv << text(row.scene) << "," << text(row.path) << "," << text(s.precision) << ","
          << text(row.frame) << "," << text(row.test) << "," << text(row.refine) << ","
          << sig(row.step) << "," << row.width << "," << row.height << "," << sig(row.gpu_ms.p50)
          << "," << sig(row.gpu_ms.p95) << "," << sig(row.wall_ms.p50) << ","
          << sig(row.evals_per_pixel) << "," << r.metric.metric << "," << sig(p.error) << ","
          << (p.optimal ? "yes" : "no");
      for (const AccuracyFigure& f : accuracy_figures()) csv << "," << sig(figure(row, f.field));
      csv << "," << sig(figure(row, "compared")) << "," << sig(figure(row, "reference_roots"))
          << "\n";
    }
  return csv.str();
}

std::string pareto_json(const ParetoResult& r, const std::string& date) {
  nlohmann::json series = nlohmann::json::array();
  for (const ParetoSeries& s : r.series) {
    nlohmann::json points = nlohmann::json::array();
    for (const ParetoPoint& p : s.points) {
      const BenchRow& row = r.bench.rows[p.row];
      nlohmann::json accuracy = nlohmann::json::object();
      for (const auto& [k, v] : row.accuracy) accuracy[k] = json_number(v);
      points.push_back({{"step", p.step},
                        {"cost", json_number(p.cost)},
                        {"error", json_number(p.error)},
                        {"pareto_optimal", p.optimal},
                        {"gpu_ms", json_distribution(row.gpu_ms, false)},
                        {"wall_ms", json_distribution(row.wall_ms, false)},
                        {"evals_per_pixel", json_number(row.evals_per_pixel)},
                        {"accuracy", accuracy}});
    }
    series.push_back({{"name", s.name()},
                      {"path", s.path},
                      {"precision", s.precision},
                      {"device", device_of(r, s.path)},
                      {"test", s.test},
                      {"refine", s.refine},
                      {"points", points}});
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const BenchRow& row : r.bench.rows)
    if (!row.ok())
      failed.push_back({{"path", row.path},
                        {"test", row.test},
                        {"refine", row.refine},
                        {"step", row.step},
                        {"error", row.error}});
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPath& s : r.bench.skipped)
    skipped.push_back({{"path", s.path}, {"reason", s.reason}, {"failed", s.failed}});
  const nlohmann::json doc = {
      {"isotrace", json_build()},
      {"date", date},
      {"scene", r.scene},
      {"width", r.width},
      {"height", r.height},
      {"metric", {{"name", r.metric.metric}, {"field", r.metric.field}, {"label", r.metric.label}}},
      {"cost", r.cost == ParetoCost::time ? "time" : "evals"},
      {"cost_label", cost_label(r.cost)},
      {"request", {{"warmup", r.bench.request.warmup}, {"frames", r.bench.request.frames}}},
      {"series", series},
      {"failed", failed},
      {"unavailable", skipped},
      {"refused", r.bench.refused},
  };
  return doc.dump(2) + "\n";
}

std::vector<std::string> write_pareto_files(const ParetoResult& r, const std::string& dir) {
  // The files are one result: staged beside `dir` and swapped into place together
  // (staged_folder.h), so a folder never holds the figure of one sweep and the CSV of another.
  StagedFolder staged(dir);
  const std::filesystem::path s(staged.path()), d(dir);
  write_text_file((s / "pareto.svg").string(), pareto_svg(r));
  write_text_file((s / "pareto.csv").string(), pareto_csv(r));
  const std::string date = utc_timestamp();
  write_text_file((s / "pareto.json").string(), pareto_json(r, date));
  const std::string md = pareto_markdown(r, "pareto.svg", date);
  write_text_file((s / "report.md").string(), md);
  const std::string html = write_html_report("isotrace pareto: " + visible_text(r.scene), md,
                                             s.string(), {"pareto.svg"});
  staged.commit({"pareto.svg", "pareto.csv", "pareto.json", "report.md", html});
  return {(d / "pareto.svg").string(), (d / "pareto.csv").string(), (d / "pareto.json").string(),
          (d / "report.md").string(), (d / html).string()};
}

}  // namespace isotrace
