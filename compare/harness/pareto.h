// Speed against error (docs/pareto/): one scene through the bench matrix over interval tests
// x refiners x steps, each row measured against the certified reference, and read as a Pareto
// figure -- the error figure chosen on x, the price of a frame on y, one curve per path x test
// x refiner through its steps. A point is on the front when no other point of the same path is
// at most as costly and at most as wrong, and better in one of the two. Writing the figure and
// its tables is pareto_output.h's job.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/reference/reference_tracer.h"
#include "compare/harness/accuracy_figures.h"
#include "compare/harness/bench_matrix.h"

namespace isotrace {

// What a frame costs, on y.
enum class ParetoCost {
  time,         // GPU time per frame, median, ms (for host paths the render loop's own time)
  evaluations,  // function evaluations per pixel, mean (the same on every device)
};

struct ParetoSpec {
  std::string scene;  // a scene file
  std::vector<std::string> paths{path_name(PathId::cpu)};
  // Empty: every interval test, every refiner of common/march/methods.h.
  std::vector<std::string> tests, refiners;
  std::vector<double> steps;            // at least two, else there is no curve
  std::optional<ImageSize> size;        // empty: the scene's own
  std::string metric = "wrong_pixels";  // an accuracy_figures() metric or field name
  ParetoCost cost = ParetoCost::time;
  RenderRequest request{1, 5};
  PathOptions path_options;
  std::vector<codegen::Precision> precisions;  // BenchSpec::precisions: a curve per scalar
  std::string frame;                           // BenchSpec::frame
  reference::ReferenceOptions reference;
  PathRegistry registry;
  std::ostream* log = nullptr;
  std::function<void(size_t done, size_t total, const std::string& row)> progress;
};

struct ParetoPoint {
  size_t row = 0;  // index into ParetoResult::bench.rows
  double step = 0;
  double cost = 0;       // y
  double error = 0;      // x: the metric's value
  bool optimal = false;  // on its path's Pareto front
};

struct ParetoSeries {
  // The path and the scalar it marched in: a front is drawn per path and precision, which
  // are two machines as far as cost goes. precision is "float" or "double".
  std::string path, precision, test, refine;
  std::vector<ParetoPoint> points;  // ascending step; rows that failed are left out

  std::string machine() const { return precision == "double" ? path + " double" : path; }
  std::string name() const { return machine() + " " + test + "+" + refine; }
};

struct ParetoResult {
  BenchResult bench;  // every row, with all its accuracy figures
  AccuracyFigure metric;
  ParetoCost cost = ParetoCost::time;
  std::string scene;
  int width = 0, height = 0;
  std::vector<ParetoSeries> series;  // path, then test, then refiner, in the bench's order
};

// Throws isotrace::Error for an unknown metric, fewer than two steps, or a bad scene, before
// anything renders.
ParetoResult run_pareto(const ParetoSpec& spec);

// Marks ParetoPoint::optimal over all series of each path (exposed for tests).
void mark_pareto_front(std::vector<ParetoSeries>& series);

// "time" | "evals" -> ParetoCost; isotrace::Error naming --cost otherwise.
ParetoCost parse_pareto_cost(const std::string& text);
std::string cost_label(ParetoCost cost);  // the y axis' label, with its unit

}  // namespace isotrace
