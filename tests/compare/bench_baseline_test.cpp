// The bench's baseline is a path that was asked for: the first of --paths unless --baseline
// names one. No other path renders to be diffed against (the cpu path at 1920x1080 cost a GPU
// host minutes before its first row), and the summary and reports say which path it is and why.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "compare/cli/commands.h"
#include "compare/harness/bench_matrix.h"
#include "compare/paths/path_table.h"
#include "fake_paths.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

TEST(BenchBaseline, IsTheFirstPathAskedForAndNoOtherPathIsMade) {
  PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, false}}});
  std::multiset<std::string> made;
  registry.make = [make = registry.make, &made](const std::string& name,
                                                const PathOptions& options) {
    made.insert(name);
    return make(name, options);
  };
  BenchSpec spec;
  spec.scenes = {"scenes/default.toml"};
  spec.paths = {"twin"};
  spec.sizes = {{24, 14}};
  spec.request = RenderRequest{0, 1};
  spec.registry = registry;
  std::ostringstream log;
  spec.log = &log;
  const BenchResult result = run_bench_matrix(spec);
  EXPECT_EQ(result.baseline, "twin");
  EXPECT_EQ(result.baseline_from, kBaselineFirstPath);
  EXPECT_EQ(baseline_text(result), "twin (the first of --paths)");
  EXPECT_NE(log.str().find("baseline: twin (the first of --paths)\n"), std::string::npos)
      << log.str();
  EXPECT_EQ(made.count("cpu"), 0u) << "the cpu path was not asked for";
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_EQ(result.rows[0].path, "twin");
  ASSERT_TRUE(result.rows[0].diff.has_value());
  EXPECT_EQ(result.rows[0].diff->hit_mismatches, 0u) << "the baseline against itself";
}

// What a user on a machine with llvmpipe meets: `bench --paths glsl-compute` diffs against
// glsl-compute, says so on stdout, in the JSON and in the Markdown, and has no cpu row.
TEST(BenchBaseline, ABenchOfGlslComputeAloneNamesItAsTheBaselineAndRunsNoCpuRow) {
  if (auto why = path_table_registry().unavailable("glsl-compute", PathOptions{}))
    GTEST_SKIP() << "glsl-compute cannot run here: " << *why;
  testing::ScratchDir scratch("bench-baseline");
  BenchArgs args;
  args.scenes = {"scenes/default.toml"};
  args.paths = "glsl-compute";
  args.sizes = {"24x14"};
  args.frames = 1;
  args.warmup = 0;
  args.accuracy = false;
  args.output = scratch.file("glsl");
  std::ostringstream out, log;
  ASSERT_EQ(run_bench(args, out, &log), 0);
  EXPECT_NE(out.str().find("baseline: glsl-compute (the first of --paths)\n"), std::string::npos)
      << out.str();
  EXPECT_NE(log.str().find("baseline: glsl-compute (the first of --paths)"), std::string::npos)
      << log.str();
  const nlohmann::json j =
      nlohmann::json::parse(test_support::read_text_file(args.output + ".json"));
  EXPECT_EQ(j.at("baseline"), "glsl-compute");
  EXPECT_EQ(j.at("baseline_from"), "the first of --paths");
  ASSERT_EQ(j.at("rows").size(), 1u);
  for (const auto& row : j.at("rows")) EXPECT_EQ(row.at("path"), "glsl-compute");
  const std::string md = test_support::read_text_file(args.output + ".md");
  EXPECT_NE(md.find("against the baseline, glsl-compute (the first of --paths)."),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("## cpu"), std::string::npos) << md;

  // --baseline still names one, and the reports say it was named.
  BenchArgs named = args;
  named.paths = "glsl-compute,cpu";
  named.baseline = "cpu";
  named.output = scratch.file("named");
  std::ostringstream named_out;
  ASSERT_EQ(run_bench(named, named_out, nullptr), 0);
  EXPECT_NE(named_out.str().find("baseline: cpu (--baseline)\n"), std::string::npos)
      << named_out.str();
}

}  // namespace
}  // namespace isotrace
