// `isotrace bench`: one row per cell of the matrix, in CSV and JSON alike; the poster's table of
// three scenes x four configurations per path; the diff against the baseline at each cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "common/error.h"
#include "common/march/method_names.h"
#include "compare/cli/commands.h"
#include "compare/harness/bench_matrix.h"
#include "compare/paths/path_table.h"
#include "compare/report/bench_output.h"
#include "compare/report/poster_table.h"
#include "fake_paths.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

// Splits one CSV line, honouring quotes ("a, b" is one field; "" is a quote).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) rows.push_back(csv_fields(line));
  return rows;
}

BenchSpec tiny_matrix(const PathRegistry& registry) {
  BenchSpec spec;
  spec.scenes = {"scenes/default.toml", "scenes/examples/sphere-implicit.toml"};
  spec.paths = {"cpu", "twin"};
  spec.tests = {"sign", "taylor"};
  spec.refiners = {"ridders"};
  spec.steps = {0.3, 0.6};
  spec.sizes = {{32, 18}};
  spec.request = RenderRequest{0, 2};
  spec.registry = registry;
  return spec;
}

TEST(BenchMatrix, OneRowPerCellInCsvAndJsonWithItsFrameStatisticsAndDiff) {
  // The twin reports a work-group size, as glsl-compute does: its rows say which.
  const PathRegistry registry =
      testing::fake_registry({{"twin", {"Fake twin", {{"gl.work_group", "16x8"}}, false}}});
  const BenchSpec spec = tiny_matrix(registry);
  size_t progress_calls = 0, last_total = 0;
  BenchSpec with_progress = spec;
  with_progress.progress = [&](size_t done, size_t total, const std::string&) {
    ++progress_calls;
    EXPECT_EQ(done, progress_calls);
    last_total = total;
  };
  const BenchResult result = run_bench_matrix(with_progress);
  const size_t expected = 2 /*scenes*/ * 2 /*paths*/ * 2 /*tests*/ * 1 * 2 /*steps*/ * 1;
  ASSERT_EQ(result.rows.size(), expected);
  EXPECT_EQ(progress_calls, expected);
  EXPECT_EQ(last_total, expected);
  EXPECT_EQ(result.baseline, "cpu");
  EXPECT_EQ(result.baseline_from, kBaselineFirstPath);

  std::set<std::tuple<std::string, std::string, std::string, double, int>> cells;
  for (const BenchRow& r : result.rows) {
    ASSERT_TRUE(r.ok()) << r.error;
    cells.insert({r.scene, r.path, r.test, r.step, r.width});
    EXPECT_EQ(r.refine, "ridders");
    EXPECT_EQ(r.gl_work_group, r.path == "twin" ? "16x8" : "");
    EXPECT_EQ(r.width, 32);
    EXPECT_EQ(r.gpu_ms.n, 2u);
    EXPECT_EQ(r.wall_ms.n, 2u);
    EXPECT_GT(r.fps_mean, 0.0);
    // Mean of the per-frame rates: at least the rate of the mean time (AM-HM), at most the
    // rate of the fastest frame.
    EXPECT_GE(r.fps_mean, 1000.0 / r.gpu_ms.mean * (1 - 1e-12));
    EXPECT_LE(r.fps_mean, 1000.0 / r.gpu_ms.min * (1 + 1e-12));
    ASSERT_TRUE(r.diff.has_value());
    // The twin is the cpu path under another name: identical to the baseline at every cell.
    EXPECT_EQ(r.diff->hit_mismatches, 0u) << r.scene << " " << r.path;
    EXPECT_TRUE(r.diff->colour_identical());
  }
  EXPECT_EQ(cells.size(), expected) << "every cell is a distinct row";

  const auto csv = csv_rows(bench_csv(result));
  ASSERT_EQ(csv.size(), expected + 1);
  EXPECT_EQ(csv[0], bench_csv_columns());
  for (const auto& row : csv) EXPECT_EQ(row.size(), csv[0].size());
  const auto column = [&](const std::string& name) {
    return size_t(std::find(csv[0].begin(), csv[0].end(), name) - csv[0].begin());
  };
  EXPECT_EQ(csv[1][column("gpu_n")], "2");
  EXPECT_EQ(csv[1][column("psnr_db")], "inf");
  EXPECT_EQ(csv[1][column("hit_mismatches")], "0");
  EXPECT_EQ(csv[1][column("device")], result.rows[0].device) << "quoted where it has commas";

  const nlohmann::json j = nlohmann::json::parse(bench_json(result, "d"));
  ASSERT_EQ(j.at("rows").size(), expected);
  EXPECT_EQ(j.at("baseline"), "cpu");
  EXPECT_EQ(j.at("baseline_from"), "the first of --paths");
  for (const auto& row : j.at("rows")) {
    EXPECT_EQ(row.at("gpu_ms").at("n"), 2);
    EXPECT_TRUE(std::isfinite(row.at("gpu_ms").at("p95").get<double>()));
    EXPECT_TRUE(std::isfinite(row.at("wall_ms").at("p50").get<double>()));
    EXPECT_EQ(row.at("diff").at("psnr_db"), "inf");
  }
}

// --precisions float,double: the matrix once per scalar, each row saying which. The cpu and
// glsl-compute paths march in both; a cell whose program GLSL lacks something for in double
// (blobby's sin) is listed as refused, with the reason, and has no row.
TEST(BenchMatrix, PrecisionsRunTheMatrixOncePerScalarAndEveryRowSaysWhichAndInWhatFrame) {
  BenchSpec spec;
  spec.scenes = {"scenes/hard/far-object.toml", "scenes/poster/blobby.toml"};
  spec.paths = {"cpu", "glsl-compute"};
  spec.tests = {"taylor"};
  spec.refiners = {"ridders"};
  spec.sizes = {{32, 18}};
  spec.request = RenderRequest{0, 1};
  spec.registry = path_table_registry();
  spec.precisions = {codegen::Precision::f32, codegen::Precision::f64};
  spec.frame = "global";
  const bool gl = !spec.registry.unavailable("glsl-compute", PathOptions{});
  const BenchResult result = run_bench_matrix(spec);
  // Float: 2 scenes x (cpu, glsl-compute); double: cpu on both, glsl-compute on far-object.
  ASSERT_EQ(result.rows.size(), gl ? 7u : 4u);
  EXPECT_EQ(result.rows.front().path, "cpu");
  EXPECT_EQ(result.rows.front().precision, "float");
  EXPECT_EQ(result.rows.back().precision, "double");
  size_t glsl_double = 0;
  for (const BenchRow& r : result.rows) {
    EXPECT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.frame, "global");
    if (r.path == "glsl-compute" && r.precision == "double") {
      ++glsl_double;
      EXPECT_EQ(r.scene, "far-object") << "blobby's sin has no double in GLSL";
    }
  }
  EXPECT_EQ(glsl_double, gl ? 1u : 0u);
  if (gl) {
    const auto refused =
        std::find_if(result.refused.begin(), result.refused.end(), [](const auto& line) {
          return line.rfind("blobby: glsl-compute double left out: ", 0) == 0;
        });
    ASSERT_NE(refused, result.refused.end());
    EXPECT_NE(refused->find("GLSL has no double-precision sin"), std::string::npos) << *refused;
  } else {
    EXPECT_TRUE(std::any_of(result.skipped.begin(), result.skipped.end(),
                            [](const SkippedPath& s) { return s.path == "glsl-compute"; }));
  }
  const auto csv = csv_rows(bench_csv(result));
  const size_t precision =
      size_t(std::find(csv[0].begin(), csv[0].end(), "precision") - csv[0].begin());
  const size_t frame = size_t(std::find(csv[0].begin(), csv[0].end(), "frame") - csv[0].begin());
  ASSERT_LT(precision, csv[0].size());
  ASSERT_LT(frame, csv[0].size());
  EXPECT_EQ(csv.back()[precision], "double");
  EXPECT_EQ(csv.back()[frame], "global");
}

TEST(BenchMatrix, SamplesAreAMatrixDimensionAndEveryRowSaysHowManyRaysAPixelTook) {
  BenchSpec spec;
  spec.scenes = {"scenes/examples/mirror-torus.toml"};
  spec.paths = {"cpu"};
  spec.sizes = {{24, 14}};
  spec.samples = {1, 4};
  spec.request = RenderRequest{0, 1};
  spec.registry = path_table_registry();
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 2u);
  ASSERT_TRUE(result.rows[0].ok() && result.rows[1].ok());
  EXPECT_EQ(result.rows[0].samples, 1);
  EXPECT_EQ(result.rows[1].samples, 4);
  EXPECT_EQ(result.rows[1].size_label(), "24x14, 4 samples");
  // Four rays a pixel march four times (the sub-sample rays differ, so not exactly 4x).
  const double ratio = result.rows[1].evals_per_pixel / result.rows[0].evals_per_pixel;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
  const auto csv = csv_rows(bench_csv(result));
  const size_t samples =
      size_t(std::find(csv[0].begin(), csv[0].end(), "samples") - csv[0].begin());
  ASSERT_LT(samples, csv[0].size());
  EXPECT_EQ(csv[1][samples], "1");
  EXPECT_EQ(csv[2][samples], "4");
  // A count that is not a square is the scene's own rule's error, before anything renders.
  spec.samples = {3};
  EXPECT_THROW(run_bench_matrix(spec), Error);
}

TEST(BenchCsv, FiguresOfAChannelTheSetLacksAreNotApplicableNotZero) {
  BenchResult result;
  for (ChannelSet set : {ChannelSet::full, ChannelSet::display, ChannelSet::depth}) {
    BenchRow row;
    row.scene = "torus";
    row.path = "cuda";
    FrameDiff diff;  // all zero: what an unmeasured channel's figures read
    diff.channel_set = set;
    row.diff = diff;
    result.rows.push_back(row);
  }
  const auto csv = csv_rows(bench_csv(result));
  const auto column = [&](const std::string& name) {
    return size_t(std::find(csv[0].begin(), csv[0].end(), name) - csv[0].begin());
  };
  // full: every figure; display: no hit mask nor Z; depth: no colour.
  EXPECT_EQ(csv[1][column("hit_mismatches")], "0");
  EXPECT_EQ(csv[1][column("psnr_db")], "inf");
  EXPECT_EQ(csv[2][column("hit_mismatches")], "n/a");
  EXPECT_EQ(csv[2][column("median_abs_dz")], "n/a");
  EXPECT_EQ(csv[2][column("psnr_db")], "inf");
  EXPECT_EQ(csv[3][column("hit_mismatches")], "0");
  EXPECT_EQ(csv[3][column("psnr_db")], "n/a");
  EXPECT_EQ(csv[3][column("rgb_rmse")], "n/a");
}

TEST(BenchMatrix, BaselineOutsideThePathListIsRenderedForTheDiffButIsNoRow) {
  const PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, false}}});
  BenchSpec spec = tiny_matrix(registry);
  spec.paths = {"twin"};
  spec.baseline = "cpu";
  spec.scenes = {"scenes/default.toml"};
  spec.steps = {};
  const BenchResult result = run_bench_matrix(spec);
  EXPECT_EQ(result.baseline_from, kBaselineNamed);
  ASSERT_EQ(result.rows.size(), 2u);
  for (const BenchRow& r : result.rows) {
    EXPECT_EQ(r.path, "twin");
    EXPECT_EQ(r.baseline, "cpu");
    EXPECT_EQ(r.step, 0.3) << "no --steps: the scene's own step";
    ASSERT_TRUE(r.diff.has_value());
    EXPECT_EQ(r.diff->hit_mismatches, 0u);
  }
}

TEST(BenchMatrix, BaselineThatCannotRunIsAnError) {
  BenchSpec spec = tiny_matrix(testing::fake_registry({{"twin", {}}}));
  spec.baseline = "broken";
  EXPECT_THROW(run_bench_matrix(spec), Error);
}

TEST(BenchMatrix, UnavailableAndFailingPathsAreReportedWhileTheRestRun) {
  const PathRegistry registry =
      testing::fake_registry({{"twin", {}}, {"flaky", {"Fake flaky", {}, true}}});
  BenchSpec spec = tiny_matrix(registry);
  spec.scenes = {"scenes/default.toml"};
  spec.steps = {};
  spec.tests = {};
  spec.paths = {"cpu", "broken", "flaky"};
  std::ostringstream log;
  spec.log = &log;
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 2u);
  EXPECT_TRUE(result.rows[0].ok());
  EXPECT_EQ(result.rows[1].path, "flaky");
  EXPECT_NE(result.rows[1].error.find("simulated failure"), std::string::npos);
  ASSERT_EQ(result.skipped.size(), 1u);
  EXPECT_EQ(result.skipped[0].path, "broken");
  EXPECT_NE(log.str().find("broken: unavailable (no such device (simulated))"), std::string::npos);
  const auto csv = csv_rows(bench_csv(result));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[2][1], "flaky");
  EXPECT_EQ(csv[2].back().find("flaky: simulated failure"), 0u) << csv[2].back();
  const auto gpu_n = size_t(std::find(csv[0].begin(), csv[0].end(), "gpu_n") - csv[0].begin());
  ASSERT_LT(gpu_n, csv[2].size());
  EXPECT_EQ(csv[2][gpu_n], "") << "a failed row has no figures";
}

TEST(BenchMatrix, BadOptionIsAnErrorBeforeAnythingRenders) {
  const PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, true}}});
  BenchSpec spec = tiny_matrix(registry);
  spec.scenes.push_back("tests/scene/bad/negative-step.toml");
  int rendered = 0;
  spec.progress = [&](size_t, size_t, const std::string&) { ++rendered; };
  EXPECT_THROW(run_bench_matrix(spec), Error);
  EXPECT_EQ(rendered, 0);
  EXPECT_THROW(parse_image_size("320x"), Error);
  EXPECT_THROW(parse_image_size("0x10"), Error);
  EXPECT_EQ(parse_image_size("320x180").height, 180);
}

TEST(BenchFps, IsTheMeanAndSampleStdOfPerFrameRates) {
  double mean = 0, std = 0;
  fps_of({10.0, 20.0}, mean, std);  // 100 fps and 50 fps
  EXPECT_DOUBLE_EQ(mean, 75.0);
  EXPECT_NEAR(std, std::sqrt(1250.0), 1e-12);
  fps_of({}, mean, std);
  EXPECT_TRUE(std::isnan(mean));
}

// Rows of the table under the heading of one path's section.
size_t table_rows_in_section(const std::string& md, const std::string& heading) {
  const size_t start = md.find(heading);
  if (start == std::string::npos) return 0;
  std::istringstream in(md.substr(start));
  std::string line;
  std::getline(in, line);  // the heading
  size_t rows = 0;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) break;
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    ++rows;
  }
  return rows >= 2 ? rows - 2 : 0;  // header and separator
}

TEST(PosterTable, ThreeScenesTimesFourConfigurationsPerPathWithFpsAndOurColumns) {
  const PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, false}}});
  BenchSpec spec = poster_spec("scenes/poster");
  spec.paths = {"cpu", "twin"};
  spec.sizes = {{24, 14}};
  spec.request = RenderRequest{0, 1};
  spec.registry = registry;
  const BenchResult result = run_bench_matrix(spec);
  // Every test on each scene, but descartes on blobby (not a polynomial): left out, listed;
  // with bisection and ridders, and taylor with each other refiner.
  const size_t configurations =
      (3u * interval_test_names().size() - 1u) * 2u + 3u * (refiner_names().size() - 2u);
  ASSERT_EQ(result.rows.size(), configurations * 2u);
  ASSERT_EQ(result.refused.size(), 1u);
  std::set<std::pair<std::string, std::string>> cells;
  for (const BenchRow& r : result.rows)
    if (r.path == "cpu") cells.insert({r.scene, r.configuration()});
  EXPECT_EQ(cells.size(), configurations);
  EXPECT_TRUE(cells.count({"torus", "descartes + ridders"}));
  EXPECT_TRUE(cells.count({"blobby", "interval + bisection"}));
  EXPECT_TRUE(cells.count({"blobby", "taylor + ridders"}));
  EXPECT_TRUE(cells.count({"three-spheres", "sign + bisection"}));
  EXPECT_TRUE(cells.count({"blobby", "taylor + brent"}));
  EXPECT_TRUE(cells.count({"torus", "taylor + newton"}));
  EXPECT_FALSE(cells.count({"torus", "interval + newton"})) << "the poster's 49, not 100";
  for (const BenchRow& r : result.rows)
    if (r.scene == "blobby") {
      EXPECT_EQ(r.step, 0.5) << "each scene keeps its own step";
    }

  const std::string md = poster_markdown(result);
  EXPECT_EQ(table_rows_in_section(md, "## cpu on "), configurations) << md;
  EXPECT_EQ(table_rows_in_section(md, "## twin on Fake twin"), configurations) << md;
  for (const char* column :
       {"mean fps", "std fps", "GPU p50 ms", "GPU p95 ms", "wall p50 ms", "hit mismatches vs cpu"})
    EXPECT_NE(md.find(column), std::string::npos) << column;
}

TEST(BenchCommand, WritesCsvJsonAndForThePosterItsMarkdownPrintedLast) {
  testing::ScratchDir scratch("bench-command");
  BenchArgs args;
  args.poster = true;
  args.paths = "cpu";
  args.sizes = {"24x14"};
  args.frames = 1;
  args.warmup = 0;
  args.output = scratch.file("poster");
  std::ostringstream out;
  ASSERT_EQ(run_bench(args, out, nullptr), 0);
  for (const char* ext : {".csv", ".json", ".md"})
    EXPECT_TRUE(fs::exists(args.output + ext)) << ext;
  const std::string md = test_support::read_text_file(args.output + ".md");
  const std::string printed = out.str();
  ASSERT_GE(printed.size(), md.size());
  EXPECT_EQ(printed.substr(printed.size() - md.size()), md);
  // Every configuration that applies to each poster scene (descartes not on blobby).
  const size_t rows =
      (3u * interval_test_names().size() - 1u) * 2u + 3u * (refiner_names().size() - 2u);
  EXPECT_EQ(csv_rows(test_support::read_text_file(args.output + ".csv")).size(), 1u + rows);
  EXPECT_EQ(
      nlohmann::json::parse(test_support::read_text_file(args.output + ".json")).at("rows").size(),
      rows);

  BenchArgs both = args;
  both.scenes = {"scenes/default.toml"};
  EXPECT_THROW(run_bench(both, out, nullptr), Error) << "--poster picks its own scenes";
  BenchArgs none = args;
  none.poster = false;
  EXPECT_THROW(run_bench(none, out, nullptr), Error);
}

TEST(BenchRefusals, ABenchLeavesOutTheCellsATestRefusesAndRefusesABenchOfNoneLeft) {
  BenchSpec spec = poster_spec("scenes/poster");
  spec.tests = {"descartes"};
  spec.refiners = {"bisection"};
  spec.extra_methods.clear();
  spec.paths = {"cpu"};
  spec.sizes = {{16, 9}};
  spec.request = RenderRequest{0, 1};
  spec.registry = testing::fake_registry({});
  const BenchResult r = run_bench_matrix(spec);
  EXPECT_EQ(r.rows.size(), 2u);  // three-spheres and torus
  ASSERT_EQ(r.refused.size(), 1u);
  EXPECT_NE(r.refused[0].find("blobby"), std::string::npos) << r.refused[0];
  spec.scenes = {"scenes/poster/blobby.toml"};
  EXPECT_THROW(run_bench_matrix(spec), Error);
}

}  // namespace
}  // namespace isotrace
