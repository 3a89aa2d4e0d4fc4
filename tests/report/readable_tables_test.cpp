// report.md's tables name what they show in words; internal keys
// ("dt.n", "reference.ms", "threshold.absolute", "correct_hits", "march.step") stay in
// report.json, where scripts read them.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/cli/commands.h"
#include "compare/report/option_labels.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

TEST(ReadableTables, ReportMarkdownHoldsNoInternalKeyAndReportJsonKeepsThemAll) {
  testing::ScratchDir scratch("readable-tables");
  CompareArgs args;
  args.scene = "scenes/default.toml";
  args.paths = "cpu";
  args.output = scratch.file("report");
  args.overrides.width = 32;
  args.overrides.height = 18;
  args.frames = 2;
  args.warmup = 0;
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);
  const std::string md = test_support::read_text_file(fs::path(args.output) / "report.md");
  for (const char* key :
       {"dt.n", "dt.median", "reference.ms", "reference.uncertain", "threshold.absolute",
        "threshold.relative", "correct_hits", "reference_roots", "path_hits", "invalid_roots",
        "march.step", "march.test", "image.width", "camera.eye", "gl_workgroup", "cuda_math",
        "params.R", "surface[0]", "march.frame"})
    EXPECT_EQ(md.find(key), std::string::npos) << key << " in report.md";
  EXPECT_NE(md.find("| correct hits |"), std::string::npos);
  EXPECT_NE(md.find("| marching step (--step) |"), std::string::npos);
  EXPECT_NE(md.find("| frame surfaces are evaluated in (--frame) | local |"), std::string::npos);
  EXPECT_NE(md.find("| scalar of the march (--precision) | float |"), std::string::npos);
  EXPECT_NE(md.find("| CUDA math mode (--cuda-math) | fmad |"), std::string::npos);
  EXPECT_NE(md.find("| CUDA elementary functions (--cuda-libm) | outline |"), std::string::npos);
  EXPECT_NE(md.find("| CUDA warps an SM at least (--cuda-occupancy) | ptxas's choice |"),
            std::string::npos);
  EXPECT_NE(md.find("A hit is correct within max(0.001, 0.0001 t)"), std::string::npos);

  const nlohmann::json j =
      nlohmann::json::parse(test_support::read_text_file(fs::path(args.output) / "report.json"));
  const auto& accuracy = j.at("paths")[0].at("accuracy");
  for (const char* key : {"dt.n", "reference.ms", "threshold.absolute", "correct_hits"})
    EXPECT_TRUE(accuracy.contains(key)) << key;
  EXPECT_TRUE(j.at("options").contains("march.step"));
}

TEST(OptionLabels, KnownKeysReadAsWordsWithTheirFlagAndTheRestWithoutPunctuation) {
  EXPECT_EQ(option_label("march.step"), "marching step (--step)");
  EXPECT_EQ(option_label("params.R"), "parameter R");
  EXPECT_EQ(option_label("surface[1]"), "surface 1");
  EXPECT_EQ(option_label("future.new_key"), "future new key");
}

}  // namespace
}  // namespace isotrace
