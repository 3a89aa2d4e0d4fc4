// Every error figure of `bench` and `compare` comes from the certified reference: the columns
// are there, they agree with measure_accuracy on the same frame, and the reference is rendered
// once per (scene, size), not once per row.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/cpu/cpu_render.h"
#include "common/reference/reference_render.h"
#include "common/scene/scene_loader.h"
#include "compare/cli/commands.h"
#include "compare/harness/accuracy.h"
#include "compare/harness/accuracy_figures.h"
#include "compare/harness/bench_matrix.h"
#include "compare/report/bench_output.h"
#include "compare/report/compare_report.h"
#include "compare/report/poster_table.h"
#include "tests/compare/fake_paths.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

// Two sizes, two tests, two steps of one scene: four rows per size.
BenchSpec two_sizes() {
  BenchSpec spec;
  spec.scenes = {"scenes/poster/torus.toml"};
  spec.paths = {"cpu"};
  spec.tests = {"sign", "taylor"};
  spec.refiners = {"ridders"};
  spec.steps = {0.3, 0.6};
  spec.sizes = {{32, 18}, {40, 24}};
  spec.request = RenderRequest{0, 1};
  spec.registry = testing::fake_registry({});
  return spec;
}

TEST(ReferenceAccuracyHook, KeepsTheReferencesOfSeveralSizesUpToItsPixelBudget) {
  Scene scene = load_scene("scenes/poster/torus.toml");
  CpuRenderOptions cpu;
  auto plan_at = [&](int w, int h) {
    scene.image = {w, h};
    return make_plan(scene);
  };
  const Plan a = plan_at(32, 18), b = plan_at(40, 22);
  const Frame fa = render_frame<float>(a, cpu), fb = render_frame<float>(b, cpu);
  auto rendered = [](const std::map<std::string, double>& fields) {
    return fields.at("reference.ms") > 0;
  };
  // Room for both: a, b, a renders twice.
  const ReferenceAccuracyHook roomy = reference_accuracy_hook({1e-10, 100000, 2});
  EXPECT_TRUE(rendered(roomy(a, fa)));
  EXPECT_TRUE(rendered(roomy(b, fb)));
  EXPECT_FALSE(rendered(roomy(a, fa)));
  EXPECT_FALSE(rendered(roomy(b, fb)));
  // Room for the newest only: every change of size renders again, and the figures agree.
  const ReferenceAccuracyHook tight = reference_accuracy_hook({1e-10, 100000, 2}, 1);
  const auto first = tight(a, fa);
  EXPECT_TRUE(rendered(tight(b, fb)));
  const auto again = tight(a, fa);
  EXPECT_TRUE(rendered(again));
  EXPECT_FALSE(rendered(tight(a, fa)));
  EXPECT_EQ(again.at("missed_roots"), first.at("missed_roots"));
  EXPECT_EQ(again.at("dt.max"), first.at("dt.max"));
}

TEST(BenchAccuracy, ReferenceIsRenderedOncePerSceneAndSizeAndServesEveryRowOfIt) {
  BenchSpec spec = two_sizes();
  spec.accuracy = reference_accuracy_hook({1e-10, 100000, 2});
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 8u);
  std::set<int> rendered_for;  // widths whose row rendered the reference
  size_t renders = 0;
  for (const BenchRow& r : result.rows) {
    ASSERT_TRUE(r.ok()) << r.error;
    if (r.accuracy.at("reference.ms") > 0) ++renders, rendered_for.insert(r.width);
    EXPECT_EQ(r.accuracy.at("pixels"), double(r.width * r.height));
  }
  EXPECT_EQ(renders, 2u) << "one reference per size, not one per row";
  EXPECT_EQ(rendered_for.size(), 2u);
  // The rows keep the documented order: scene, test, refiner, step, then size.
  ASSERT_EQ(result.rows[0].test, "sign");
  EXPECT_EQ(result.rows[0].step, 0.3);
  EXPECT_EQ(result.rows[0].width, 32);
  EXPECT_EQ(result.rows[1].width, 40);
  EXPECT_EQ(result.rows[2].step, 0.6);
  EXPECT_EQ(result.rows[4].test, "taylor");
}

TEST(BenchAccuracy, ErrorColumnsAreTheReferencesFiguresForTheRowsFrame) {
  BenchSpec spec = two_sizes();
  spec.sizes = {{48, 27}};
  spec.tests = {"sign"};
  spec.steps = {0.6};
  spec.accuracy = reference_accuracy_hook({1e-10, 100000, 2});
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 1u);
  const BenchRow& row = result.rows[0];

  Scene scene = load_scene("scenes/poster/torus.toml");
  Overrides o;
  o.test = "sign";
  o.step = 0.6;
  o.width = 48;
  o.height = 27;
  apply_overrides(scene, o);
  const Plan plan = make_plan(scene);
  CpuRenderOptions cpu;
  const Frame frame = render_frame<float>(plan, cpu);
  const AccuracyReport direct = measure_accuracy(frame, render_reference(plan, {1e-10, 100000, 2}),
                                                 accuracy_options_for(plan), reference_probe(plan));
  EXPECT_EQ(row.accuracy.at("missed_roots"), double(direct.missed_roots));
  EXPECT_EQ(row.accuracy.at("wrong_pixels"), double(direct.missed_roots + direct.false_hits +
                                                    direct.early_hits + direct.wrong_roots));
  EXPECT_GT(row.accuracy.at("missed_roots"), 0.0) << "sign test at step 0.6 misses silhouette";
  EXPECT_EQ(row.accuracy.at("dt.p99"), direct.dt.p99);
  EXPECT_EQ(row.accuracy.at("invalid_shaded"), 0.0);
  double steps = 0;
  for (std::uint32_t n : frame.steps) steps += n;
  EXPECT_DOUBLE_EQ(row.evals_per_pixel, steps / double(frame.pixel_count()));

  // In the CSV: every error figure, by name, and the evaluations per pixel.
  const std::string csv = bench_csv(result);
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const AccuracyFigure& f : accuracy_figures())
    EXPECT_NE(header.find(std::string("acc.") + f.field), std::string::npos) << f.field;
  EXPECT_NE(header.find("evals_per_pixel"), std::string::npos);
}

TEST(BenchCommand, ErrorColumnsAreOnByDefaultAndOffWithNoAccuracy) {
  testing::ScratchDir scratch("bench-accuracy");
  BenchArgs args;
  args.scenes = {"scenes/poster/torus.toml"};
  args.paths = "cpu";
  args.sizes = {"24x14"};
  args.frames = 1;
  args.warmup = 0;
  for (bool accuracy : {true, false}) {
    args.accuracy = accuracy;
    args.output = scratch.file(accuracy ? "with" : "without");
    std::ostringstream out;
    ASSERT_EQ(run_bench(args, out, nullptr), 0);
    const nlohmann::json j =
        nlohmann::json::parse(test_support::read_text_file(args.output + ".json"));
    const auto& acc = j.at("rows").at(0).at("accuracy");
    EXPECT_EQ(acc.contains("missed_roots"), accuracy);
    EXPECT_EQ(
        test_support::read_text_file(args.output + ".csv").find("acc.dt.p99") != std::string::npos,
        accuracy);
  }
}

TEST(PosterTable, CarriesTheReferencesErrorFiguresWhenTheRowsHaveThem) {
  BenchSpec spec = poster_spec("scenes/poster");
  spec.paths = {"cpu"};
  spec.tests = {"sign"};
  spec.refiners = {"bisection"};
  spec.extra_methods.clear();
  spec.sizes = {{24, 14}};
  spec.request = RenderRequest{0, 1};
  spec.registry = testing::fake_registry({});
  const std::string without = poster_markdown(run_bench_matrix(spec));
  spec.accuracy = reference_accuracy_hook({1e-10, 100000, 2});
  const std::string with = poster_markdown(run_bench_matrix(spec));
  for (const char* column : {"missed roots", "wrong roots", "\\|dt\\| p99", "invalid shaded"}) {
    EXPECT_EQ(without.find(column), std::string::npos) << column;
    EXPECT_NE(with.find(column), std::string::npos) << column;
  }
}

TEST(CompareAccuracy, ReportAndSummaryGiveEveryPathsErrorsAgainstTheReference) {
  testing::ScratchDir scratch("compare-accuracy");
  CompareArgs args;
  args.scene = "scenes/poster/torus.toml";
  args.paths = "cpu";
  args.output = scratch.file("report");
  args.overrides.width = 32;
  args.overrides.height = 18;
  args.warmup = 0;
  args.frames = 1;
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);
  EXPECT_NE(out.str().find("cpu vs reference: "), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(" shaded; "), std::string::npos) << out.str();
  const std::string md = test_support::read_text_file(scratch.file("report/report.md"));
  EXPECT_NE(md.find("## Accuracy against the reference"), std::string::npos);
  EXPECT_NE(md.find("| missed roots"), std::string::npos);
  EXPECT_NE(md.find("| invalid shaded"), std::string::npos);
  const nlohmann::json j =
      nlohmann::json::parse(test_support::read_text_file(scratch.file("report/report.json")));
  bool found = false;
  for (const auto& p : j.at("paths"))
    found |= p.at("accuracy").contains("dt.median") && p.at("accuracy").contains("uncertain");
  EXPECT_TRUE(found) << j.dump(1);
}

}  // namespace
}  // namespace isotrace
