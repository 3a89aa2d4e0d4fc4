#include "compare/harness/pareto.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "common/error.h"
#include "common/march/method_names.h"
#include "compare/harness/accuracy.h"

namespace isotrace {
namespace {

double cost_of(const BenchRow& row, ParetoCost cost) {
  return cost == ParetoCost::time ? row.gpu_ms.p50 : row.evals_per_pixel;
}

double error_of(const BenchRow& row, const AccuracyFigure& metric) {
  auto it = row.accuracy.find(metric.field);
  return it == row.accuracy.end() ? std::nan("") : it->second;
}

}  // namespace

ParetoCost parse_pareto_cost(const std::string& text) {
  if (text == "time") return ParetoCost::time;
  if (text == "evals") return ParetoCost::evaluations;
  throw Error("expected time or evals, got '" + text + "'", {}, "--cost");
}

std::string cost_label(ParetoCost cost) {
  return cost == ParetoCost::time ? "frame time, median (ms)"
                                  : "function evaluations per pixel, mean";
}

void mark_pareto_front(std::vector<ParetoSeries>& series) {
  // O(n^2) over the points of one path: a figure has tens of them.
  for (ParetoSeries& s : series)
    for (ParetoPoint& p : s.points) {
      p.optimal = std::isfinite(p.cost) && std::isfinite(p.error);
      for (const ParetoSeries& o : series) {
        if (o.machine() != s.machine()) continue;
        for (const ParetoPoint& q : o.points) {
          if (!p.optimal) break;
          const bool no_worse = q.cost <= p.cost && q.error <= p.error;
          const bool better = q.cost < p.cost || q.error < p.error;
          if (no_worse && better) p.optimal = false;
        }
      }
    }
}

ParetoResult run_pareto(const ParetoSpec& spec) {
  const AccuracyFigure* metric = find_accuracy_figure(spec.metric);
  if (!metric)
    throw Error("unknown error metric '" + spec.metric +
                    "' (known: " + std::string(accuracy_metric_list()) + ")",
                {}, "--metric");
  if (spec.steps.size() < 2)
    throw Error("a Pareto curve needs at least two steps, e.g. --steps 0.05,0.1,0.2,0.4", {},
                "--steps");

  BenchSpec bench;
  bench.scenes = {spec.scene};
  bench.paths = spec.paths;
  bench.tests = spec.tests.empty() ? interval_test_names() : spec.tests;
  bench.refiners = spec.refiners.empty() ? refiner_names() : spec.refiners;
  bench.steps = spec.steps;
  if (spec.size) bench.sizes = {*spec.size};
  bench.request = spec.request;
  bench.path_options = spec.path_options;
  bench.precisions = spec.precisions;
  bench.frame = spec.frame;
  // The error of every point comes from the reference, rendered once for the scene (one
  // geometry) and shared by every row.
  bench.accuracy = reference_accuracy_hook(spec.reference);
  bench.registry = spec.registry;
  // The figure reads no diff against a baseline; the bench's own, the first path asked for,
  // renders nothing that was not asked for.
  bench.log = spec.log;
  bench.progress = spec.progress;

  ParetoResult result;
  result.bench = run_bench_matrix(bench);
  result.metric = *metric;
  result.cost = spec.cost;

  std::map<std::tuple<std::string, std::string, std::string, std::string>, size_t> index;
  for (size_t i = 0; i < result.bench.rows.size(); ++i) {
    const BenchRow& row = result.bench.rows[i];
    result.scene = row.scene;
    result.width = row.width;
    result.height = row.height;
    const std::string precision = row.precision.empty() ? "float" : row.precision;
    const auto key = std::make_tuple(row.path, precision, row.test, row.refine);
    auto [it, fresh] = index.try_emplace(key, result.series.size());
    if (fresh) result.series.push_back({row.path, precision, row.test, row.refine, {}});
    if (!row.ok()) continue;
    ParetoPoint p;
    p.row = i;
    p.step = row.step;
    p.cost = cost_of(row, spec.cost);
    p.error = error_of(row, *metric);
    result.series[it->second].points.push_back(p);
  }
  // The bench's order is scene, test, refiner, step, path: group by path first (in the order
  // the paths first appear), so that the legend reads path by path.
  std::map<std::string, size_t> path_rank;
  for (const ParetoSeries& s : result.series) path_rank.try_emplace(s.machine(), path_rank.size());
  std::stable_sort(result.series.begin(), result.series.end(),
                   [&](const ParetoSeries& a, const ParetoSeries& b) {
                     return path_rank.at(a.machine()) < path_rank.at(b.machine());
                   });
  for (ParetoSeries& s : result.series)
    std::stable_sort(s.points.begin(), s.points.end(),
                     [](const ParetoPoint& a, const ParetoPoint& b) { return a.step < b.step; });
  mark_pareto_front(result.series);
  return result;
}

}  // namespace isotrace
