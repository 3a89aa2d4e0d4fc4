// `isotrace compare` end to end through the same function the CLI calls: the report folder
// holds report.json with every field, report.md whose links all resolve, each path's EXR and
// PNG, the heatmaps of each pair and a well-formed SVG figure; a bad scene writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/expr/text.h"
#include "common/image/exr.h"
#include "common/scene/scene_loader.h"
#include "compare/cli/commands.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"
#include "xml_check.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

CompareArgs small_compare(const std::string& dir, const std::string& paths) {
  CompareArgs args;
  args.scene = "scenes/default.toml";
  args.paths = paths;
  args.output = dir;
  args.overrides.width = 96;
  args.overrides.height = 54;
  args.frames = 3;
  args.warmup = 1;
  return args;
}

void expect_distribution(const json& d, size_t n, const std::string& what) {
  ASSERT_TRUE(d.is_object()) << what;
  EXPECT_EQ(d.at("n").get<size_t>(), n) << what;
  for (const char* key : {"mean", "std", "cv", "min", "p25", "p50", "p75", "p95", "p99", "max"}) {
    ASSERT_TRUE(d.at(key).is_number()) << what << "." << key << " = " << d.at(key);
    EXPECT_TRUE(std::isfinite(d.at(key).get<double>())) << what << "." << key;
  }
  EXPECT_GT(d.at("min").get<double>(), 0.0) << what;
  EXPECT_LE(d.at("min").get<double>(), d.at("p50").get<double>()) << what;
  EXPECT_LE(d.at("p50").get<double>(), d.at("p95").get<double>()) << what;
  EXPECT_LE(d.at("p95").get<double>(), d.at("max").get<double>()) << what;
  EXPECT_GE(d.at("std").get<double>(), 0.0) << what;
  size_t counted = 0;
  for (const auto& c : d.at("histogram").at("counts")) counted += c.get<size_t>();
  EXPECT_EQ(counted, n) << what << ": the histogram holds every frame";
}

// One compare run shared by the tests that only read its output.
class CompareReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new testing::ScratchDir("compare-report");
    dir_ = scratch_->file("report");
    std::ostringstream out;
    // "all" is every path that can run here; the repeated cpu gives a pair that must be
    // identical, since the cpu path is deterministic.
    run_compare(small_compare(dir_, "all,cpu"), out);
    stdout_ = out.str();
    report_ = json::parse(test_support::read_text_file(fs::path(dir_) / "report.json"));
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }

  static testing::ScratchDir* scratch_;
  static std::string dir_, stdout_;
  static json report_;
};
testing::ScratchDir* CompareReport::scratch_ = nullptr;
std::string CompareReport::dir_, CompareReport::stdout_;
json CompareReport::report_;

TEST_F(CompareReport, JsonCarriesSceneOptionsBuildAndDate) {
  EXPECT_EQ(report_.at("scene").at("name"), "torus");
  EXPECT_EQ(report_.at("scene").at("path"), "scenes/default.toml");
  // Every option of the plan, with the command line's overrides applied.
  Scene scene = load_scene("scenes/default.toml");
  Overrides size;
  size.width = 96;
  size.height = 54;
  apply_overrides(scene, size);
  const auto options = make_plan(scene).options();
  ASSERT_EQ(report_.at("options").size(), options.size());
  for (const auto& [key, value] : options) EXPECT_EQ(report_.at("options").at(key), value) << key;
  EXPECT_EQ(report_.at("options").at("image.width"), "96");
  EXPECT_EQ(report_.at("request").at("frames"), 3);
  EXPECT_EQ(report_.at("request").at("warmup"), 1);
  EXPECT_EQ(report_.at("request").at("cuda_math"), "fmad");
  EXPECT_FALSE(report_.at("isotrace").at("version").get<std::string>().empty());
  EXPECT_FALSE(report_.at("isotrace").at("git").get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(report_.at("date").get<std::string>(),
                               std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << report_.at("date");
  EXPECT_TRUE(report_.at("unavailable").is_array());
  EXPECT_TRUE(report_.at("notes").is_array());
}

TEST_F(CompareReport, EveryPathHasDeviceDriverAndSeparateGpuAndWallStatisticsOfEveryFrame) {
  const json& paths = report_.at("paths");
  ASSERT_GE(paths.size(), 2u);
  EXPECT_EQ(paths[0].at("label"), "cpu");
  EXPECT_EQ(paths.back().at("label"), "cpu-2");
  EXPECT_EQ(paths.back().at("path"), "cpu");
  for (const json& p : paths) {
    const std::string label = p.at("label");
    EXPECT_FALSE(p.at("device").get<std::string>().empty()) << label;
    EXPECT_FALSE(p.at("driver").get<std::string>().empty()) << label;
    EXPECT_EQ(p.at("frames"), 3) << label;
    expect_distribution(p.at("gpu_ms"), 3, label + ".gpu_ms");
    expect_distribution(p.at("wall_ms"), 3, label + ".wall_ms");
    EXPECT_EQ(p.at("samples").at("gpu_ms").size(), 3u) << label;
    EXPECT_EQ(p.at("samples").at("wall_ms").size(), 3u) << label;
    const size_t hits = p.at("hit_pixels");
    EXPECT_GT(hits, 0u) << label << ": the torus fills part of the picture";
    EXPECT_LT(hits, 96u * 54u) << label;
    EXPECT_TRUE(p.at("accuracy").is_object()) << label;
    EXPECT_TRUE(fs::exists(fs::path(dir_) / p.at("files").at("exr").get<std::string>()));
    EXPECT_TRUE(fs::exists(fs::path(dir_) / p.at("files").at("png").get<std::string>()));
  }
}

TEST_F(CompareReport, EveryPairIsDiffedAndTimedAndTheRepeatedCpuRunIsIdentical) {
  const size_t runs = report_.at("paths").size();
  const json& pairs = report_.at("pairs");
  ASSERT_EQ(pairs.size(), runs * (runs - 1) / 2);
  bool saw_repeat = false;
  for (const json& pair : pairs) {
    const std::string name =
        pair.at("a").get<std::string>() + " vs " + pair.at("b").get<std::string>();
    const json& d = pair.at("diff");
    EXPECT_EQ(d.at("pixels"), 96 * 54) << name;
    EXPECT_EQ(d.at("hit_mismatches").get<size_t>(),
              d.at("only_a").get<size_t>() + d.at("only_b").get<size_t>())
        << name;
    EXPECT_EQ(d.at("abs_dz").at("n"), d.at("common_hits")) << name;
    ASSERT_TRUE(pair.at("wall_ratio").is_object()) << name;
    if (pair.contains("gpu_ratio_na")) {
      // A path whose GPU clock does not bracket its work: no GPU ratio, its reason instead.
      EXPECT_TRUE(pair.at("gpu_ratio").is_null()) << name;
      EXPECT_FALSE(pair.at("gpu_ratio_na").get<std::string>().empty()) << name;
    } else {
      const json& r = pair.at("gpu_ratio");
      ASSERT_TRUE(r.is_object()) << name;
      EXPECT_LE(r.at("lo").get<double>(), r.at("ratio").get<double>()) << name;
      EXPECT_LE(r.at("ratio").get<double>(), r.at("hi").get<double>()) << name;
      EXPECT_EQ(r.at("confidence"), 0.95) << name;
    }
    for (const char* kind : {"colour", "depth", "hit_mask"})
      EXPECT_TRUE(fs::exists(fs::path(dir_) / pair.at("heatmaps").at(kind).get<std::string>()))
          << name << " " << kind;
    if (pair.at("a") == "cpu" && pair.at("b") == "cpu-2") {
      saw_repeat = true;
      EXPECT_EQ(d.at("hit_mismatches"), 0);
      EXPECT_EQ(d.at("psnr_db"), "inf");
      EXPECT_EQ(d.at("rgb_rmse"), 0.0);
      EXPECT_EQ(d.at("abs_dz").at("max"), 0.0);
      EXPECT_GT(d.at("common_hits").get<size_t>(), 0u);
    } else if (d.at("psnr_db").is_number()) {
      EXPECT_TRUE(std::isfinite(d.at("psnr_db").get<double>())) << name;
    }
  }
  EXPECT_TRUE(saw_repeat);
}

TEST_F(CompareReport, MarkdownLinksOnlyToFilesThatExist) {
  const std::string md = test_support::read_text_file(fs::path(dir_) / "report.md");
  ASSERT_FALSE(md.empty());
  std::set<std::string> links;
  const std::regex link(R"(\]\(([^)]+)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator();
       ++it)
    links.insert((*it)[1]);
  EXPECT_TRUE(links.count("frame-times.svg"));
  EXPECT_TRUE(links.count("cpu.png"));
  EXPECT_TRUE(links.count("cpu-vs-cpu-2-hitmask.png"));
  for (const std::string& l : links) EXPECT_TRUE(fs::exists(fs::path(dir_) / l)) << l;
  for (const json& p : report_.at("paths"))
    EXPECT_NE(md.find(p.at("device").get<std::string>()), std::string::npos);
}

TEST_F(CompareReport, FrameTimeFiguresAreWellFormedSvgNamingEveryPath) {
  for (const char* name : {"frame-times.svg", "wall-times.svg"}) {
    const std::string svg = test_support::read_text_file(fs::path(dir_) / name);
    EXPECT_EQ(testing::xml_problem(svg), "") << name;
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << name;
    // Each legend entry starts with the path's label.
    for (const json& p : report_.at("paths"))
      EXPECT_NE(svg.find(expr::cat({">", p.at("label").get<std::string>(), ": "})),
                std::string::npos)
          << name << ": " << p.at("label");
  }
  EXPECT_NE(
      test_support::read_text_file(fs::path(dir_) / "frame-times.svg").find("GPU time per frame"),
      std::string::npos);
  EXPECT_NE(
      test_support::read_text_file(fs::path(dir_) / "wall-times.svg").find("wall time per frame"),
      std::string::npos);
  EXPECT_EQ(report_.at("figures").at("wall_times"), "wall-times.svg");
}

TEST_F(CompareReport, ExrOfEachPathReadsBackWithItsPathAndOptions) {
  const Frame f = read_exr((fs::path(dir_) / "cpu-2.exr").string());
  EXPECT_EQ(f.width, 96);
  EXPECT_EQ(f.height, 54);
  EXPECT_EQ(f.metadata.at("path"), "cpu");
  EXPECT_EQ(f.metadata.at("march.test"), "taylor");
}

TEST_F(CompareReport, SummaryGivesMediansPerPathAndMismatchesPerPair) {
  for (const json& p : report_.at("paths"))
    EXPECT_NE(stdout_.find("  " + p.at("label").get<std::string>() + " "), std::string::npos);
  EXPECT_NE(stdout_.find("gpu median"), std::string::npos);
  EXPECT_NE(stdout_.find("wall median"), std::string::npos);
  EXPECT_NE(stdout_.find("cpu vs cpu-2: 0 hit mismatches, median |dZ| 0, PSNR inf dB"),
            std::string::npos)
      << stdout_;
  EXPECT_NE(stdout_.find("report.md"), std::string::npos);
}

TEST_F(CompareReport, ImagesOfDifferentPathsMatchWithinTheGoldenTolerances) {
  // Whatever else runs here (glsl on llvmpipe, cuda on a GPU) renders what cpu renders.
  for (const json& pair : report_.at("pairs")) {
    const json& d = pair.at("diff");
    EXPECT_LE(d.at("hit_mismatches").get<size_t>(), 6u) << pair.at("a") << " vs " << pair.at("b");
    EXPECT_LE(d.at("abs_dz").at("p50").get<double>(), 1e-4);
  }
}

TEST(CompareCommand, BadSceneIsAnErrorAndWritesNoReport) {
  testing::ScratchDir scratch("compare-bad");
  const std::string dir = scratch.file("report");
  CompareArgs args = small_compare(dir, "cpu");
  args.scene = "tests/scene/bad/unknown-key-typo.toml";
  std::ostringstream out;
  try {
    run_compare(args, out);
    FAIL() << "a bad scene must throw";
  } catch (const Error& e) {
    EXPECT_NE(e.where().file.find("unknown-key-typo.toml"), std::string::npos) << e.format();
    EXPECT_GT(e.where().line, 0) << e.format();
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "report.json"));
  EXPECT_FALSE(fs::exists(dir)) << "not even the folder is made";
}

TEST(CompareCommand, BrokenExpressionIsAnErrorAndWritesNoReport) {
  testing::ScratchDir scratch("compare-bad-expr");
  const std::string scene = scratch.file("broken.toml");
  std::ofstream(scene) << "[[surface]]\nf = \"x^2 + * y\"\nbounds = { center = [0.0, 0.0, "
                          "0.0], radius = 1.0 }\n";
  CompareArgs args = small_compare(scratch.file("report"), "cpu");
  args.scene = scene;
  std::ostringstream out;
  EXPECT_THROW(run_compare(args, out), Error);
  EXPECT_FALSE(fs::exists(scratch.file("report")));
}

TEST(CompareCommand, AFolderUsedAgainKeepsNoFileOfTheEarlierReportThatThisOneDidNotWrite) {
  testing::ScratchDir scratch("compare-again");
  const std::string dir = scratch.file("report");
  std::ostringstream out;
  CompareArgs args = small_compare(dir, "cpu,reference");
  args.accuracy = false;
  ASSERT_EQ(run_compare(args, out), 0);
  ASSERT_TRUE(fs::exists(fs::path(dir) / "reference.exr"));
  ASSERT_TRUE(fs::exists(fs::path(dir) / "cpu-vs-reference-colour.png"));
  // Files of someone else's, in the same folder: the earlier report does not name them.
  std::ofstream(fs::path(dir) / "notes.txt") << "mine";
  std::ofstream(fs::path(dir) / "mine.png") << "mine";

  args.paths = "cpu";
  ASSERT_EQ(run_compare(args, out), 0);
  for (const char* gone : {"reference.exr", "reference.png", "cpu-vs-reference-colour.png",
                           "cpu-vs-reference-depth.png", "cpu-vs-reference-hitmask.png"})
    EXPECT_FALSE(fs::exists(fs::path(dir) / gone)) << gone;
  for (const char* kept : {"cpu.exr", "cpu.png", "report.json", "report.md", "frame-times.svg",
                           "notes.txt", "mine.png"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / kept)) << kept;
  const json report = json::parse(test_support::read_text_file(fs::path(dir) / "report.json"));
  ASSERT_EQ(report.at("paths").size(), 1u);
}

TEST(CompareCommand, UnavailablePathIsReportedInOneLineAndTheOthersCarryOn) {
  // The design's paths that this machine cannot run: every one is reported, none is fatal.
  PathOptions options;
  std::string missing;
  for (const char* name : {"cuda", "glsl", "glsl-compute"})
    if (unavailable_reason(name, options)) missing = name;
  if (missing.empty()) GTEST_SKIP() << "every path runs here; see CompareSelection tests";
  testing::ScratchDir scratch("compare-unavailable");
  const std::string dir = scratch.file("report");
  std::ostringstream out;
  EXPECT_EQ(run_compare(small_compare(dir, "cpu," + missing), out), 0);
  EXPECT_NE(out.str().find("  " + missing + ": unavailable ("), std::string::npos) << out.str();
  const json report = json::parse(test_support::read_text_file(fs::path(dir) / "report.json"));
  ASSERT_EQ(report.at("paths").size(), 1u);
  EXPECT_EQ(report.at("paths")[0].at("label"), "cpu");
  ASSERT_EQ(report.at("unavailable").size(), 1u);
  EXPECT_EQ(report.at("unavailable")[0].at("path"), missing);
  EXPECT_FALSE(report.at("unavailable")[0].at("reason").get<std::string>().empty());
  EXPECT_EQ(report.at("pairs").size(), 0u);
}

// `isotrace compare scenes/default.toml --specialize constants` and `--specialize runtime`: both
// run every GPU path this machine has (glsl-compute on llvmpipe here, cuda too on a GPU host),
// give the same picture, and their report.json says which ran, per run and for the request.
TEST(CompareCommand, BothSpecialisationPoliciesRunAndTheReportSaysWhichRan) {
  const PathOptions probe;
  std::vector<std::string> gpu;
  for (const PathInfo& p : path_infos())
    if (p.emitter && !unavailable_reason(std::string(p.name), probe)) gpu.emplace_back(p.name);
  if (gpu.empty()) GTEST_SKIP() << "no GPU path runs here (no GL 4.5, no CUDA)";
  testing::ScratchDir scratch("compare-specialize");
  std::map<std::string, json> reports;
  for (const std::string policy : {"runtime", "constants"}) {
    std::string paths = "cpu";
    for (const std::string& g : gpu) paths += "," + g;
    CompareArgs args = small_compare(scratch.file(policy), paths);
    args.path_options.specialize = *codegen::parse_specialization(policy);
    std::ostringstream out;
    ASSERT_EQ(run_compare(args, out), 0);
    EXPECT_NE(out.str().find("GPU programs specialised on " + policy), std::string::npos)
        << out.str();
    const json report =
        json::parse(test_support::read_text_file(fs::path(scratch.file(policy)) / "report.json"));
    EXPECT_EQ(report.at("request").at("specialize"), policy);
    for (const json& run : report.at("paths")) {
      const bool host = run.at("path") == "cpu";
      EXPECT_EQ(run.at("specialize"), host ? "" : policy) << run.at("path");
      EXPECT_EQ(run.at("metadata").contains("specialize"), !host) << run.at("path");
    }
    for (const json& pair : report.at("pairs"))
      EXPECT_EQ(pair.at("diff").at("hit_mismatches").get<size_t>(), 0u)
          << pair.at("a") << " vs " << pair.at("b") << " (" << policy << ")";
    reports[policy] = report;
  }
  EXPECT_EQ(reports["runtime"].at("paths").size(), reports["constants"].at("paths").size());
}

}  // namespace
}  // namespace isotrace
