// A progress bar with the time left only on a terminal, nothing in a log; and
// --json, the summary as one JSON object that a script can read.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/cli/commands.h"
#include "compare/cli/progress_bar.h"
#include "tests/image/scratch_dir.h"

namespace isotrace {
namespace {

TEST(Progress, TimeLeftReadsInSecondsThenMinutes) {
  EXPECT_EQ(time_left_text(4.4), "about 4 s left");
  EXPECT_EQ(time_left_text(65), "about 1 min 05 s left");
  EXPECT_EQ(time_left_text(-1), "");
}

TEST(Progress, NothingIsWrittenWhenTheStreamIsNotATerminal) {
  std::ostringstream log;
  ProgressCallback callback;
  EXPECT_EQ(attach_progress_bar(&log, callback), nullptr);
  EXPECT_FALSE(callback);
  ProgressBar bar(log, false);
  bar.update(1, 2, "row");
  bar.finish();
  EXPECT_EQ(log.str(), "");
}

TEST(Progress, OnATerminalTheLineIsRedrawnInPlaceAndClearedAtTheEnd) {
  std::ostringstream tty;
  {
    ProgressBar bar(tty, true);
    bar.update(0, 4, "rendering cpu");
  }
  EXPECT_EQ(tty.str().rfind("\r[", 0), 0u) << tty.str();
  EXPECT_NE(tty.str().find("0/4 rendering cpu"), std::string::npos);
  EXPECT_NE(tty.str().find("\r\033[K"), std::string::npos) << "a clean line for the results";
}

TEST(SummaryJson, CompareWithJsonPrintsOneObjectWithTheFilesAndTheFigures) {
  testing::ScratchDir scratch("summary-json");
  CompareArgs args;
  args.scene = "scenes/default.toml";
  args.paths = "cpu,cpu";
  args.output = scratch.file("report");
  args.overrides.width = 32;
  args.overrides.height = 18;
  args.frames = 2;
  args.warmup = 0;
  args.json = true;
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j.at("files").at("html"), args.output + "/report.html");
  ASSERT_EQ(j.at("paths").size(), 2u);
  EXPECT_TRUE(j.at("paths")[0].at("wall_p50_ms").is_number());
  EXPECT_EQ(j.at("pairs")[0].at("hit_mismatches"), 0);
  EXPECT_TRUE(j.at("paths")[0].at("accuracy").contains("wrong_pixels"));
}

}  // namespace
}  // namespace isotrace
