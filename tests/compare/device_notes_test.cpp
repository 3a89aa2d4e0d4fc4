// What the reports say about the devices: the Hopper note, the driver, and the CUDA math mode
// beside every GLSL-vs-CUDA ratio.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/scene/scene_loader.h"
#include "compare/harness/device_notes.h"
#include "compare/report/compare_report.h"
#include "fake_paths.h"

namespace isotrace {
namespace {

TEST(HopperDetection, DataCentreHopperNamesAreRecognisedInCudaAndGlSpellings) {
  for (const char* name :
       {"NVIDIA H100 80GB HBM3", "NVIDIA H100 PCIe", "NVIDIA H200", "NVIDIA GH200 480GB",
        "NVIDIA H800", "NVIDIA H20", "NVIDIA H100 80GB HBM3/PCIe/SSE2", "NVIDIA H200 NVL"})
    EXPECT_TRUE(is_hopper_datacentre(name)) << name;
}

TEST(HopperDetection, OtherGpusAndLookalikeNumbersAreNot) {
  for (const char* name : {"NVIDIA GeForce RTX 4090", "NVIDIA A100-SXM4-80GB", "NVIDIA L40S",
                           "llvmpipe (LLVM 15.0.6, 256 bits)", "Intel(R) Xeon(R) x 2 threads",
                           "NVIDIA RTX A2000", "Quadro H2000", "NVIDIA B200", ""})
    EXPECT_FALSE(is_hopper_datacentre(name)) << name;
}

TEST(HopperNote, NamesTheDeviceTheTwoTpcsAndPointsToTheComputeRow) {
  const std::string note = hopper_note({{"glsl", "NVIDIA H100 80GB HBM3/PCIe/SSE2"},
                                        {"glsl-compute", "NVIDIA H100 80GB HBM3/PCIe/SSE2"},
                                        {"cuda", "NVIDIA H100 80GB HBM3"}});
  EXPECT_NE(note.find("NVIDIA H100 80GB HBM3"), std::string::npos) << note;
  EXPECT_NE(note.find("two of its TPCs can run pixel shaders"), std::string::npos) << note;
  EXPECT_NE(note.find("8 ROPs"), std::string::npos) << note;
  EXPECT_NE(note.find("`glsl-compute` row (glsl-compute / cuda)"), std::string::npos) << note;
  EXPECT_EQ(hopper_note({{"glsl", "NVIDIA GeForce RTX 4090/PCIe/SSE2"}}), "");
}

TEST(HopperNote, SaysHowToGetTheLikeForLikeFigureWhenComputeDidNotRun) {
  const std::string note = hopper_note({{"glsl", "NVIDIA H200/PCIe/SSE2"}});
  EXPECT_NE(note.find("--paths glsl-compute,cuda"), std::string::npos) << note;
}

TEST(DriverText, ComesFromWhatEachPathWroteIntoItsFrame) {
  EXPECT_EQ(driver_of({{"gl.version", "4.5 (Core Profile) Mesa 22.3.6"}, {"gl.backend", "egl"}}),
            "OpenGL 4.5 (Core Profile) Mesa 22.3.6 (egl)");
  EXPECT_EQ(driver_of({{"cuda.driver", "13000"}, {"cuda.nvrtc", "13.0"}}),
            "CUDA driver 13.0, NVRTC 13.0");
  EXPECT_EQ(driver_of({{"precision", "float"}}), "none (host code)");
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "fast"}}), "math fast");
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "fmad"}}), "math fmad");
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "precise"}}), "math precise");
  EXPECT_EQ(cuda_math_mode({{"gl.version", "4.5"}}), "");
  // --cuda-libm where it matters: not under fast math, not for frames older than the key.
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "fmad"}, {"cuda.libm", "outline"}}),
            "math fmad libm outline");
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "precise"}, {"cuda.libm", "inline"}}),
            "math precise libm inline");
  EXPECT_EQ(cuda_math_mode({{"cuda.math", "fast"}, {"cuda.libm", "outline"}}), "math fast");
  // --cuda-occupancy where one was asked for, in every math mode.
  EXPECT_EQ(cuda_math_mode(
                {{"cuda.math", "fmad"}, {"cuda.libm", "outline"}, {"cuda.occupancy_asked", "0"}}),
            "math fmad libm outline");
  EXPECT_EQ(cuda_math_mode(
                {{"cuda.math", "fast"}, {"cuda.libm", "outline"}, {"cuda.occupancy_asked", "16"}}),
            "math fast occupancy 16");
}

// A comparison "on an H100", the GPU paths played by the cpu path under their names.
Comparison hopper_comparison() {
  const std::string gl = "NVIDIA H100 80GB HBM3/PCIe/SSE2";
  const std::map<std::string, std::string> gl_meta{{"gl.version", "4.5.0 NVIDIA 580.65"}};
  PathRegistry registry = testing::fake_registry(
      {{"glsl", {gl, gl_meta, false}},
       {"glsl-compute", {gl, gl_meta, false}},
       {"cuda",
        {"NVIDIA H100 80GB HBM3", {{"cuda.math", "precise"}, {"cuda.driver", "13000"}}, false}}});
  Scene scene = load_scene("scenes/default.toml");
  Overrides size;
  size.width = 32;
  size.height = 18;
  apply_overrides(scene, size);
  CompareSpec spec;
  spec.paths = {"cpu", "glsl", "glsl-compute", "cuda"};
  spec.request = RenderRequest{0, 2};
  spec.registry = registry;
  return run_comparison(make_plan(scene), spec);
}

TEST(HopperReport, MarkdownAndJsonCarryTheNoteAndTheMathModeBesideEveryGlslVsCudaRatio) {
  const Comparison c = hopper_comparison();
  ASSERT_EQ(c.runs.size(), 4u);
  const ReportFiles files = report_file_names(c);
  const std::string md = report_markdown(c, files, "2026-01-01T00:00:00Z");
  EXPECT_NE(md.find("> **Note.** NVIDIA H100 80GB HBM3"), std::string::npos);
  EXPECT_NE(md.find("two of its TPCs"), std::string::npos);
  EXPECT_NE(md.find("| `glsl` / `cuda` |"), std::string::npos);

  size_t glsl_vs_cuda = 0;
  for (const PairComparison& p : c.pairs) {
    const std::string a = c.runs[p.a].path, b = c.runs[p.b].path;
    const std::string math = pair_math_mode(c, p);
    if (is_glsl_vs_cuda(a, b)) {
      ++glsl_vs_cuda;
      EXPECT_EQ(math, "cuda math precise") << a << " / " << b;
      // The table row of this ratio carries the mode in the same line.
      const size_t row = md.find("| `" + a + "` / `" + b + "` |");
      ASSERT_NE(row, std::string::npos) << a << " / " << b;
      const std::string line = md.substr(row, md.find('\n', row) - row);
      EXPECT_NE(line.find("cuda math precise"), std::string::npos) << line;
    } else {
      EXPECT_EQ(math, "") << a << " / " << b;
    }
  }
  EXPECT_EQ(glsl_vs_cuda, 2u);

  const nlohmann::json j = nlohmann::json::parse(report_json(c, files, "2026-01-01T00:00:00Z"));
  ASSERT_FALSE(j.at("notes").empty());
  EXPECT_NE(j.at("notes")[0].get<std::string>().find("glsl-compute"), std::string::npos);
  for (const auto& pair : j.at("pairs"))
    if (pair.at("b") == "cuda" && pair.at("a") != "cpu") {
      EXPECT_EQ(pair.at("cuda_math"), "cuda math precise") << pair.at("a");
    }
  EXPECT_EQ(j.at("paths")[3].at("driver"), "CUDA driver 13.0");
  EXPECT_EQ(j.at("paths")[3].at("cuda_math"), "math precise");

  std::ostringstream summary;
  print_compare_summary(c, summary);
  EXPECT_NE(summary.str().find("(cuda math precise)"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("note: NVIDIA H100"), std::string::npos) << summary.str();
}

TEST(HopperReport, NoNoteWhenNoDeviceIsAHopperPart) {
  const PathRegistry registry =
      testing::fake_registry({{"glsl", {"llvmpipe (LLVM 15)", {}, false}}});
  Scene scene = load_scene("scenes/default.toml");
  Overrides size;
  size.width = 32;
  size.height = 18;
  apply_overrides(scene, size);
  CompareSpec spec;
  spec.paths = {"cpu", "glsl"};
  spec.request = RenderRequest{0, 1};
  spec.registry = registry;
  const Comparison c = run_comparison(make_plan(scene), spec);
  const std::string md = report_markdown(c, report_file_names(c), "d");
  EXPECT_EQ(md.find("TPC"), std::string::npos);
}

}  // namespace
}  // namespace isotrace
