// `isotrace pareto`: one curve per test x refiner through the steps, the error of every point
// from the reference, the front marked, and the figure and tables written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.h"
#include "common/march/method_names.h"
#include "compare/cli/commands.h"
#include "compare/harness/pareto.h"
#include "compare/report/pareto_output.h"
#include "compare/report/svg_plot.h"
#include "tests/compare/fake_paths.h"
#include "tests/compare/xml_check.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

ParetoSpec torus_spec() {
  ParetoSpec spec;
  spec.scene = "scenes/poster/torus.toml";
  spec.steps = {0.15, 0.3, 0.6};
  spec.size = ImageSize{48, 27};
  spec.metric = "missed_roots";
  spec.request = RenderRequest{0, 1};
  spec.registry = testing::fake_registry({});
  return spec;
}

bool dominates(const ParetoPoint& q, const ParetoPoint& p) {
  return q.cost <= p.cost && q.error <= p.error && (q.cost < p.cost || q.error < p.error);
}

TEST(Pareto, OneCurvePerTestAndRefinerThroughTheStepsWithTheFrontMarked) {
  const ParetoResult r = run_pareto(torus_spec());
  // Every test and refiner of the method tables: one curve each.
  ASSERT_EQ(r.series.size(), interval_test_names().size() * refiner_names().size());
  EXPECT_EQ(r.scene, "torus");
  EXPECT_EQ(r.width, 48);
  std::vector<const ParetoPoint*> all;
  for (const ParetoSeries& s : r.series) {
    ASSERT_EQ(s.points.size(), 3u) << s.name();
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(s.points[i].step, torus_spec().steps[i]);
      const BenchRow& row = r.bench.rows[s.points[i].row];
      EXPECT_EQ(row.test, s.test);
      EXPECT_EQ(s.points[i].error, row.accuracy.at("missed_roots"));
      EXPECT_EQ(s.points[i].cost, row.gpu_ms.p50);
      all.push_back(&s.points[i]);
    }
  }
  // The sign test misses the silhouette at the coarsest step; the Taylor test does not.
  for (const ParetoSeries& s : r.series)
    if (s.test == "sign")
      EXPECT_GT(s.points.back().error, 0.0) << s.name();
    else
      EXPECT_EQ(s.points.back().error, 0.0) << s.name();
  // The front: no optimal point is dominated; every other point is.
  size_t optimal = 0;
  for (const ParetoPoint* p : all) {
    bool dominated = false;
    for (const ParetoPoint* q : all) dominated |= dominates(*q, *p);
    EXPECT_EQ(p->optimal, !dominated);
    optimal += p->optimal;
  }
  EXPECT_GE(optimal, 1u);
}

TEST(Pareto, FrontOfConstructedPointsKeepsExactlyTheUndominated) {
  auto point = [](double cost, double error) {
    ParetoPoint p;
    p.cost = cost;
    p.error = error;
    return p;
  };
  std::vector<ParetoSeries> series = {
      {"cpu", "float", "sign", "bisection", {point(1, 10), point(2, 5), point(3, 5)}},
      {"cpu", "float", "taylor", "ridders", {point(4, 0), point(2, 6), point(1, 10)}},
      {"gpu", "float", "sign", "ridders", {point(9, 9)}},   // another path: its own front
      {"cpu", "double", "sign", "ridders", {point(9, 9)}},  // another scalar: its own front
  };
  mark_pareto_front(series);
  EXPECT_TRUE(series[0].points[0].optimal);  // cheapest (a tie with (1, 10) dominates neither)
  EXPECT_TRUE(series[0].points[1].optimal);
  EXPECT_FALSE(series[0].points[2].optimal);  // (2, 5) is as accurate and cheaper
  EXPECT_TRUE(series[1].points[0].optimal);   // the only error-free point
  EXPECT_FALSE(series[1].points[1].optimal);  // (2, 5) beats it
  EXPECT_TRUE(series[1].points[2].optimal);
  EXPECT_TRUE(series[2].points[0].optimal) << "not compared with another path's points";
  EXPECT_TRUE(series[3].points[0].optimal) << "not compared with the float points";
  EXPECT_EQ(series[3].name(), "cpu double sign+ridders");
  EXPECT_EQ(series[0].name(), "cpu sign+bisection");
}

TEST(Pareto, EvaluationsAsTheCostAreTheRowsEvaluationsPerPixel) {
  ParetoSpec spec = torus_spec();
  spec.cost = ParetoCost::evaluations;
  spec.tests = {"taylor"};
  spec.refiners = {"ridders"};
  spec.metric = "dt_p99";
  const ParetoResult r = run_pareto(spec);
  ASSERT_EQ(r.series.size(), 1u);
  const auto& pts = r.series[0].points;
  for (const ParetoPoint& p : pts) {
    EXPECT_EQ(p.cost, r.bench.rows[p.row].evals_per_pixel);
    EXPECT_EQ(p.error, r.bench.rows[p.row].accuracy.at("dt.p99"));
  }
  // A finer step costs more evaluations.
  EXPECT_GT(pts[0].cost, pts[2].cost);
}

TEST(Pareto, UnknownMetricOrASingleStepIsAnErrorBeforeAnythingRenders) {
  ParetoSpec spec = torus_spec();
  int rendered = 0;
  spec.progress = [&](size_t, size_t, const std::string&) { ++rendered; };
  spec.metric = "psnr";
  try {
    run_pareto(spec);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--metric");
    EXPECT_NE(e.message().find("missed_roots"), std::string::npos) << "lists the known ones";
  }
  spec.metric = "dt.p99";  // a field name works as well as "dt_p99"
  spec.steps = {0.3};
  EXPECT_THROW(run_pareto(spec), Error);
  EXPECT_EQ(rendered, 0);
  EXPECT_THROW(parse_pareto_cost("fps"), Error);
}

TEST(Pareto, CommandWritesTheFigureAndItsTables) {
  testing::ScratchDir scratch("pareto");
  ParetoArgs args;
  args.scene = "scenes/poster/torus.toml";
  args.steps = {0.3, 0.6};
  args.size = "40x22";
  args.tests = {"sign", "taylor"};
  args.refiners = {"bisection"};
  args.frames = 1;
  args.warmup = 0;
  args.output = scratch.file("out/torus");  // folders made as needed
  std::ostringstream out;
  ASSERT_EQ(run_pareto_command(args, out, nullptr), 0);
  EXPECT_NE(out.str().find("on the front"), std::string::npos) << out.str();

  const std::string svg = test_support::read_text_file(args.output + "/pareto.svg");
  EXPECT_EQ(testing::xml_problem(svg), "");
  EXPECT_EQ(count_of(svg, "<polyline"), 2u) << "one curve per test x refiner";
  EXPECT_NE(svg.find("cpu sign+bisection"), std::string::npos);
  EXPECT_NE(svg.find(">0.6"), std::string::npos) << "points are labelled by their step";
  EXPECT_NE(svg.find("wrong pixels"), std::string::npos) << "the default metric on x";

  const std::string csv = test_support::read_text_file(args.output + "/pareto.csv");
  EXPECT_EQ(count_of(csv, "\n"), 1u + 4u) << csv;
  EXPECT_NE(csv.find("missed_roots,false_hits,wrong_roots"), std::string::npos);
  const nlohmann::json j =
      nlohmann::json::parse(test_support::read_text_file(args.output + "/pareto.json"));
  EXPECT_EQ(j.at("metric").at("name"), "wrong_pixels");
  ASSERT_EQ(j.at("series").size(), 2u);
  EXPECT_EQ(j.at("series").at(0).at("points").size(), 2u);
  EXPECT_TRUE(j.at("series").at(0).at("points").at(0).at("accuracy").contains("invalid_shaded"));
}

TEST(SvgCurves, ZeroErrorsSitAtTheFloorOfALogAxisUnderATickReadingZero) {
  Curve c{"taylor", {0, 0, 3, 300}, {4, 3, 2, 1}, {"a", "b", "c", "d"}};
  Axes axes{"missed roots", "ms", true, true, true};
  const std::string svg = svg_curves("t", {c}, axes);
  EXPECT_EQ(count_of(svg, "<circle"), 4u) << "the zeros are drawn, not dropped";
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  EXPECT_NE(svg.find(">100</text>"), std::string::npos) << "round ticks on a log axis";
  axes.zero_floor_x = false;
  EXPECT_EQ(count_of(svg_curves("t", {c}, axes), "<circle"), 2u) << "without it, left out";
}

}  // namespace
}  // namespace isotrace
