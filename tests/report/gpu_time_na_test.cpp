// Where a path's GPU clock does not bracket its work (glsl on llvmpipe), its
// GPU figures and every GPU-time ratio with it are "n/a" with the reason, and the wall-time
// ratio is given instead: in the summary, report.md and report.json alike.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "common/scene/scene_loader.h"
#include "compare/harness/gpu_clock.h"
#include "compare/report/compare_report.h"
#include "tests/compare/fake_paths.h"

namespace isotrace {
namespace {

TEST(GpuClock, TheFragmentPathOnLlvmpipeDoesNotBracketItsWorkAndTheOthersDo) {
  EXPECT_NE(gpu_time_not_meaningful("glsl", "llvmpipe (LLVM 15.0.6, 256 bits)"), "");
  EXPECT_EQ(gpu_time_not_meaningful("glsl-compute", "llvmpipe (LLVM 15.0.6, 256 bits)"), "");
  EXPECT_EQ(gpu_time_not_meaningful("glsl", "NVIDIA H100 80GB HBM3/PCIe/SSE2"), "");
  EXPECT_EQ(gpu_time_not_meaningful("cpu", "llvmpipe"), "") << "a name, not a device match";
  EXPECT_EQ(gpu_time_not_meaningful("no-such-path", "llvmpipe"), "");
}

// cpu, glsl "on llvmpipe" and glsl-compute "on llvmpipe", all played by the cpu path.
Comparison llvmpipe_comparison() {
  const std::string llvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)";
  PathRegistry registry = testing::fake_registry(
      {{"glsl", {llvmpipe, {}, false}}, {"glsl-compute", {llvmpipe, {}, false}}});
  Scene scene = load_scene("scenes/default.toml");
  Overrides size;
  size.width = 32;
  size.height = 18;
  apply_overrides(scene, size);
  CompareSpec spec;
  spec.paths = {"cpu", "glsl", "glsl-compute"};
  spec.request = RenderRequest{0, 3};
  spec.registry = registry;
  return run_comparison(make_plan(scene), spec);
}

TEST(GpuTimeNa, EveryRatioWithTheFragmentPathIsNaWithItsReasonAndTheWallRatioStands) {
  const Comparison c = llvmpipe_comparison();
  ASSERT_EQ(c.runs.size(), 3u);
  EXPECT_NE(c.runs[1].gpu_time_na, "");
  for (const PairComparison& p : c.pairs) {
    const bool with_glsl = c.runs[p.a].path == "glsl" || c.runs[p.b].path == "glsl";
    EXPECT_EQ(p.gpu_ratio.has_value(), !with_glsl);
    EXPECT_EQ(p.gpu_ratio_na.empty(), !with_glsl);
    EXPECT_TRUE(p.wall_ratio.has_value());
  }
}

TEST(GpuTimeNa, SummaryMarkdownAndJsonSayNaWhereTheNumberWouldMeanNothing) {
  const Comparison c = llvmpipe_comparison();
  const ReportFiles files = report_file_names(c);

  std::ostringstream out;
  print_compare_summary(c, out);
  const std::string summary = out.str();
  const size_t line = summary.find("  glsl ");
  ASSERT_NE(line, std::string::npos) << summary;
  const std::string glsl_line = summary.substr(line, summary.find('\n', line) - line);
  EXPECT_NE(glsl_line.find("gpu median          n/a"), std::string::npos) << glsl_line;
  EXPECT_NE(summary.find("cpu vs glsl: "), std::string::npos);
  const size_t pair = summary.find("cpu vs glsl: ");
  const std::string pair_line = summary.substr(pair, summary.find('\n', pair) - pair);
  EXPECT_NE(pair_line.find("gpu time ratio n/a"), std::string::npos) << pair_line;
  EXPECT_NE(pair_line.find("wall time ratio "), std::string::npos) << pair_line;
  EXPECT_NE(summary.find("note: glsl on llvmpipe"), std::string::npos) << summary;

  const std::string md = report_markdown(c, files, "2026-01-01T00:00:00Z");
  const size_t row = md.find("| `cpu` / `glsl` |");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string ratio_row = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(ratio_row.find("| n/a |"), std::string::npos) << ratio_row;
  EXPECT_NE(ratio_row.find("does not bracket"), std::string::npos) << ratio_row;
  const size_t path_row = md.find("| `glsl` | llvmpipe");
  ASSERT_NE(path_row, std::string::npos);
  EXPECT_NE(md.substr(path_row, md.find('\n', path_row) - path_row).find("| n/a |"),
            std::string::npos);

  const nlohmann::json j = nlohmann::json::parse(report_json(c, files, "2026-01-01T00:00:00Z"));
  EXPECT_NE(j.at("paths")[1].at("gpu_time_na").get<std::string>(), "");
  EXPECT_EQ(j.at("paths")[0].at("gpu_time_na").get<std::string>(), "");
  for (const auto& p : j.at("pairs")) {
    const bool with_glsl = p.at("a") == "glsl" || p.at("b") == "glsl";
    EXPECT_EQ(p.at("gpu_ratio").is_null(), with_glsl) << p.at("a") << " " << p.at("b");
    EXPECT_EQ(p.contains("gpu_ratio_na"), with_glsl);
    EXPECT_TRUE(p.at("wall_ratio").is_object());
  }
}

TEST(GpuTimeNa, FrameTimeFigureLeavesTheCurveOutAndSaysWhyInTheLegend) {
  const Comparison c = llvmpipe_comparison();
  const std::string gpu = frame_time_svg(c, FrameClock::gpu);
  EXPECT_NE(gpu.find(">glsl: n/a."), std::string::npos) << gpu;
  EXPECT_EQ(gpu.find(">glsl: median"), std::string::npos);
  EXPECT_NE(frame_time_svg(c, FrameClock::wall).find(">glsl: median"), std::string::npos);
}

}  // namespace
}  // namespace isotrace
