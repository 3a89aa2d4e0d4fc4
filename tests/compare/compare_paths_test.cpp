// Which paths a comparison runs, and what happens to those that cannot: reported in one line,
// skipped, never fatal while one path still renders.
#include <gtest/gtest.h>

#include <sstream>

#include "common/error.h"
#include "common/scene/scene_loader.h"
#include "compare/harness/comparison.h"
#include "compare/harness/path_selection.h"
#include "compare/paths/path_table.h"
#include "fake_paths.h"

namespace isotrace {
namespace {

Plan tiny_plan() {
  Scene scene = load_scene("scenes/default.toml");
  Overrides size;
  size.width = 48;
  size.height = 27;
  apply_overrides(scene, size);
  return make_plan(scene);
}

CompareSpec spec_with(const PathRegistry& registry, std::vector<std::string> paths,
                      std::ostream* log = nullptr) {
  CompareSpec spec;
  spec.paths = std::move(paths);
  spec.request = RenderRequest{0, 2};
  spec.registry = registry;
  spec.log = log;
  return spec;
}

TEST(PathList, SplitsAtCommasAndTrimsBlanks) {
  EXPECT_EQ(split_list("cpu, glsl ,,cuda"), (std::vector<std::string>{"cpu", "glsl", "cuda"}));
  EXPECT_TRUE(split_list(" , ").empty());
}

TEST(CompareSelection, AllMeansEveryRunnablePathButTheReferenceAndListsTheRestAsUnavailable) {
  const PathRegistry registry = testing::fake_registry({{"glsl", {}}});
  const PathSelection s = select_paths({"all"}, PathOptions{}, registry);
  ASSERT_EQ(s.runnable.size(), 2u);
  EXPECT_EQ(s.runnable[0].path, "cpu");
  EXPECT_EQ(s.runnable[1].path, "glsl");
  ASSERT_EQ(s.unavailable.size(), 1u);
  EXPECT_EQ(s.unavailable[0].path, "broken");
  EXPECT_EQ(s.unavailable[0].reason, "no such device (simulated)");
  EXPECT_FALSE(s.unavailable[0].failed);
  // Named, the reference runs like any other path.
  EXPECT_EQ(select_paths({"reference"}, PathOptions{}, registry).runnable.size(), 1u);
}

TEST(CompareSelection, RepeatedPathRunsAgainUnderItsOwnLabelUnlessUniqueIsAsked) {
  const PathRegistry registry = testing::fake_registry({});
  const PathSelection twice = select_paths({"cpu", "cpu", "cpu"}, PathOptions{}, registry);
  ASSERT_EQ(twice.runnable.size(), 3u);
  EXPECT_EQ(twice.runnable[1].label, "cpu-2");
  EXPECT_EQ(twice.runnable[2].label, "cpu-3");
  EXPECT_EQ(twice.runnable[2].path, "cpu");
  EXPECT_EQ(select_paths({"cpu", "all"}, PathOptions{}, registry, true).runnable.size(), 1u);
}

TEST(CompareSelection, UnknownNameIsAnErrorListingTheKnownOnesBeforeAnythingRuns) {
  try {
    select_paths({"cpu", "cdua"}, PathOptions{}, testing::fake_registry({}));
    FAIL() << "an unknown path must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--paths");
    EXPECT_EQ(e.message(), "unknown path 'cdua' (known: cpu, reference, broken, or all)");
  }
}

TEST(CompareSelection, TheRealRegistryNamesTheKnownPathsForATypo) {
  try {
    select_paths({"cdua"}, PathOptions{}, path_table_registry());
    FAIL() << "an unknown path must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(),
              "unknown path 'cdua' (known: cpu, glsl, glsl-compute, cuda, reference, "
              "or all)");
  }
}

TEST(Comparison, UnavailablePathIsReportedAndSkippedNotFatal) {
  const PathRegistry registry = testing::fake_registry({{"glsl", {"Fake GL", {}, false}}});
  std::ostringstream log;
  const Comparison c =
      run_comparison(tiny_plan(), spec_with(registry, {"cpu", "broken", "glsl"}, &log));
  ASSERT_EQ(c.runs.size(), 2u);
  EXPECT_EQ(c.runs[0].label, "cpu");
  EXPECT_EQ(c.runs[1].label, "glsl");
  EXPECT_EQ(c.runs[1].device, "Fake GL");
  ASSERT_EQ(c.skipped.size(), 1u);
  EXPECT_EQ(skipped_line(c.skipped[0]), "broken: unavailable (no such device (simulated))");
  EXPECT_EQ(log.str(), "broken: unavailable (no such device (simulated))\n");
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].diff.hit_mismatches, 0u);
}

TEST(Comparison, PathThatThrowsWhileRenderingIsReportedAsFailedAndTheOthersCarryOn) {
  const PathRegistry registry = testing::fake_registry({{"cuda", {"Fake GPU", {}, true}}});
  const Comparison c = run_comparison(tiny_plan(), spec_with(registry, {"cuda", "cpu"}));
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_EQ(c.runs[0].path, "cpu");
  ASSERT_EQ(c.skipped.size(), 1u);
  EXPECT_TRUE(c.skipped[0].failed);
  EXPECT_NE(skipped_line(c.skipped[0]).find("cuda: failed (simulated failure while rendering)"),
            std::string::npos)
      << skipped_line(c.skipped[0]);
  EXPECT_TRUE(c.pairs.empty());
}

TEST(Comparison, NoPathThatCanRenderIsAnErrorNamingWhy) {
  const PathRegistry registry = testing::fake_registry({});
  try {
    run_comparison(tiny_plan(), spec_with(registry, {"broken"}));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("broken: unavailable (no such device"), std::string::npos)
        << e.message();
  }
}

TEST(Comparison, EveryRunTimesTheFramesAskedForAndCountsItsHits) {
  const PathRegistry registry = testing::fake_registry({});
  CompareSpec spec = spec_with(registry, {"cpu"});
  spec.request = RenderRequest{2, 4};
  const Comparison c = run_comparison(tiny_plan(), spec);
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_EQ(c.runs[0].gpu_ms.n, 4u) << "warm-up frames are dropped";
  EXPECT_EQ(c.runs[0].wall_ms.n, 4u);
  EXPECT_EQ(c.runs[0].hit_pixels, count_hits(c.runs[0].result.frame));
  EXPECT_GT(c.runs[0].hit_pixels, 0u);
}

TEST(Comparison, AccuracyHookFiguresLandInTheRunUnderTheirNames) {
  const PathRegistry registry = testing::fake_registry({});
  CompareSpec spec = spec_with(registry, {"cpu", "cpu"});
  int calls = 0;
  spec.accuracy = [&](const Plan& plan, const Frame& frame) {
    ++calls;
    EXPECT_EQ(frame.width, plan.image.width);
    return std::map<std::string, double>{{"missed_roots", 0.0},
                                         {"hits", double(count_hits(frame))}};
  };
  const Comparison c = run_comparison(tiny_plan(), spec);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(c.runs[1].accuracy.at("hits"), double(c.runs[1].hit_pixels));
}

}  // namespace
}  // namespace isotrace
