// What the command line refuses because it cannot honour it: an unknown path, a number that is
// not finite, and how the refusal reads (numbers as a person writes them, outside bytes
// escaped). Every case runs the real binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "common/text/printable_text.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/child_process.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;
using test_support::ChildResult;
using test_support::run_child;

const std::string kScene = std::string(ISOTRACE_SOURCE_DIR) + "/scenes/default.toml";

ChildResult isotrace(std::vector<std::string> args) {
  args.insert(args.begin(), ISOTRACE_BINARY);
  return run_child(args);
}

// The message reached the terminal as printable UTF-8 text: no control character but the
// final line break, no stray byte.
void expect_printable(const std::string& text) {
  std::string body = text;
  while (!body.empty() && body.back() == '\n') body.pop_back();
  EXPECT_EQ(printable_text(body, /*keep_line_breaks=*/true), body) << body;
}

// No number of 20 digits or more (DBL_MAX through std::to_string has 309).
void expect_no_long_number(const std::string& text) {
  EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]{20}"))) << text;
  EXPECT_FALSE(std::regex_search(text, std::regex("e\\+[0-9]"))) << text;
}

TEST(CliPaths, AnUnknownPathInCompareIsAnErrorListingTheKnownOnesAndWritesNothing) {
  testing::ScratchDir scratch("cli-unknown-path");
  const std::string dir = scratch.file("report");
  const ChildResult r = isotrace({"compare", kScene, "--paths", "cpu,vulkan", "--size", "32x18",
                                  "--frames", "1", "--warmup", "0", "--no-accuracy", "-o", dir});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--paths: unknown path 'vulkan' (known: cpu, glsl, glsl-compute, cuda, "
                       "reference, or all)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir)) << "nothing rendered, nothing written";
}

TEST(CliPaths, AnUnknownPathInBenchAndParetoIsAnErrorToo) {
  testing::ScratchDir scratch("cli-unknown-path-bench");
  const ChildResult bench = isotrace({"bench", kScene, "--paths", "cdua", "--sizes", "32x18",
                                      "--frames", "1", "-o", scratch.file("b")});
  EXPECT_EQ(bench.exit_code, 1) << bench.err;
  EXPECT_NE(bench.err.find("unknown path 'cdua' (known: cpu,"), std::string::npos) << bench.err;
  const ChildResult pareto = isotrace({"pareto", kScene, "--paths", "gls", "--steps", "0.2,0.4",
                                       "--size", "32x18", "-o", scratch.file("p")});
  EXPECT_EQ(pareto.exit_code, 1) << pareto.err;
  EXPECT_NE(pareto.err.find("unknown path 'gls'"), std::string::npos) << pareto.err;
  EXPECT_EQ(scratch.entries(), 0u);
}

TEST(CliPaths, AllStaysAndRunsWhatThisMachineHas) {
  testing::ScratchDir scratch("cli-all");
  const ChildResult r =
      isotrace({"compare", kScene, "--paths", "all", "--size", "32x18", "--frames", "1", "--warmup",
                "0", "--no-accuracy", "-o", scratch.file("report")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch.file("report") + "/report.json"));
}

// Every floating-point option, given NaN or an infinity: refused by name before anything runs.
TEST(CliNumbers, NonFiniteValuesAreRefusedInEveryNumericOption) {
  testing::ScratchDir scratch("cli-nan");
  const std::string png = scratch.file("x.png");
  const std::vector<std::vector<std::string>> cases = {
      {"render", kScene, "-o", png, "--step", "nan"},
      {"render", kScene, "-o", png, "--step", "inf"},
      {"render", kScene, "-o", png, "--tolerance", "-inf"},
      {"render", kScene, "-o", png, "--tolerance", "NaN"},
      {"check", kScene, "--step", "infinity"},
      {"compare", kScene, "-o", scratch.file("r"), "--step", "nan"},
      {"bench", kScene, "-o", scratch.file("b"), "--steps", "0.1,nan"},
      {"pareto", kScene, "-o", scratch.file("p"), "--steps", "0.1,inf"},
      {"view", kScene, "--scale", "nan"},
      {"view", kScene, "--step", "nan"},
  };
  for (const auto& args : cases) {
    const ChildResult r = isotrace(args);
    const std::string option = args[args.size() - 2];
    EXPECT_NE(r.exit_code, 0) << args[0] << " " << option << " " << args.back();
    EXPECT_NE(r.err.find(option + ": expected a finite number"), std::string::npos)
        << args[0] << ": " << r.err;
    expect_no_long_number(r.err);
  }
  EXPECT_EQ(scratch.entries(), 0u);
}

TEST(CliNumbers, RangeMessagesWriteTheirBoundsAsAPersonWould) {
  const ChildResult step = isotrace({"check", kScene, "--step", "-1"});
  EXPECT_NE(step.exit_code, 0);
  EXPECT_NE(step.err.find("--step: expected a finite number greater than 0, got '-1'"),
            std::string::npos)
      << step.err;
  expect_no_long_number(step.err);
  const ChildResult scale = isotrace({"view", kScene, "--scale", "2"});
  EXPECT_NE(scale.err.find("--scale: expected a finite number from 0.125 to 1, got '2'"),
            std::string::npos)
      << scale.err;
  const ChildResult frames = isotrace({"check", kScene, "--step", "1e999"});
  EXPECT_NE(frames.err.find("expected a finite number greater than 0, got '1e999'"),
            std::string::npos)
      << frames.err;
  const ChildResult warmup =
      isotrace({"render", kScene, "-o", "/nonexistent/x.png", "--frames", "0"});
  EXPECT_NE(warmup.err.find("--frames: expected a whole number of at least 1, got '0'"),
            std::string::npos)
      << warmup.err;
  expect_no_long_number(warmup.err);
}

TEST(CliNumbers, CheckPrintsNumbersAsAPersonWritesThem) {
  const ChildResult r =
      isotrace({"check", "--expr", "x^2+y^2+z^2-10", "--step", "0.125", "--tolerance", "1e-6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("- 10"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 0.125, tolerance 1e-6"), std::string::npos) << r.out;
  expect_no_long_number(r.out);
}

TEST(CliMessages, BytesThatAreNotPrintableUtf8AreEscapedInErrors) {
  // A scene name with an escape sequence, a NUL-free control byte and a stray UTF-8 byte.
  const ChildResult r = isotrace({"check", "sc\x1b[31mene\x01\xff.toml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sc\\x1B[31mene\\x01\\xFF.toml"), std::string::npos) << r.err;
  expect_printable(r.err);
}

TEST(CliMessages, BytesInTheCommandLinesOwnRefusalsAreEscapedToo) {
  // CLI11's "not in {...}" message quotes the value given.
  const ChildResult r = isotrace({"render", kScene, "-o", "x.png", "--path",
                                  "cu\x1b"
                                  "da\xe6"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("cu\\x1Bda\\xE6"), std::string::npos) << r.err;
  expect_printable(r.err);
  const ChildResult unknown = isotrace({"check", kScene, "--b\x07ll"});
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.err.find("--b\\x07ll"), std::string::npos) << unknown.err;
  expect_printable(unknown.err);
}

TEST(CliMessages, HelpKeepsItsLines) {
  const ChildResult r = isotrace({"render", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\n  --step"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace isotrace

namespace isotrace {
namespace {

// --channels (common/image/channel_set.h): a set that does not exist is refused naming the
// three there are, by every command that takes it; display with accuracy (which reads Z) is
// refused before anything renders; and a bench's rows say which set they timed.
TEST(CliChannels, AnUnknownSetIsAnErrorNamingTheAllowedOnes) {
  testing::ScratchDir scratch("cli-channels");
  for (const std::string command : {"render", "compare", "bench"}) {
    const std::string out = scratch.file(command + (command == "render" ? ".exr" : ""));
    const ChildResult r = isotrace({command, kScene, "--channels", "bogus", "-o", out});
    EXPECT_NE(r.exit_code, 0) << command;
    for (const char* name : {"--channels", "bogus", "full", "display", "depth"})
      EXPECT_NE(r.err.find(name), std::string::npos) << command << ": " << r.err;
  }
  EXPECT_EQ(scratch.entries(), 0u);
}

TEST(CliChannels, DisplayWithAccuracyIsRefusedBeforeRendering) {
  testing::ScratchDir scratch("cli-channels-accuracy");
  const ChildResult r = isotrace({"compare", kScene, "--paths", "cpu", "--channels", "display",
                                  "--size", "16x9", "--frames", "1", "-o", scratch.file("c")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("accuracy needs Z and the hit mask, which --channels display does not "
                       "write"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--no-accuracy"), std::string::npos) << r.err;
  EXPECT_EQ(scratch.entries(), 0u);
}

TEST(CliChannels, BenchRowsCarryTheSetAndCompareSaysWhichItUsed) {
  testing::ScratchDir scratch("cli-channels-bench");
  const std::string prefix = scratch.file("b");
  const ChildResult bench =
      isotrace({"bench", kScene, "--paths", "cpu", "--channels", "depth", "--sizes", "16x9",
                "--frames", "1", "--warmup", "0", "--no-accuracy", "-q", "-o", prefix});
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  std::ifstream csv(prefix + ".csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(header.find(",frame,channels,"), std::string::npos) << header;
  EXPECT_NE(row.find(",depth,"), std::string::npos) << row;
  const ChildResult compare =
      isotrace({"compare", kScene, "--paths", "cpu", "--channels", "display", "--no-accuracy",
                "--size", "16x9", "--frames", "1", "--warmup", "0", "-q", "-o", scratch.file("c")});
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  EXPECT_NE(compare.out.find("every path wrote --channels display"), std::string::npos)
      << compare.out;
}

}  // namespace
}  // namespace isotrace
