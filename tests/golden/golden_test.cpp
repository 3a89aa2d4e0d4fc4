// Golden-image regression: each poster scene and the two secondary-ray example scenes, rendered
// now, against the render stored in tests/golden/ when it was last looked at and approved. The
// tolerances live beside the goldens (tolerances.toml). On failure the heatmaps of the difference
// are written to <build>/golden-failures/<scene>-<path>-{colour,depth,hitmask}.png with the render
// itself, and the log names them.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "common/error.h"
#include "common/image/exr.h"
#include "common/image/png.h"
#include "common/plan.h"
#include "common/scene/scene_loader.h"
#include "compare/harness/frame_diff.h"
#include "compare/paths/path_table.h"
#include "compare/report/heatmap.h"
#include "golden_cases.h"

namespace isotrace::golden {
namespace {

const char* kTolerances = "tests/golden/tolerances.toml";

struct GoldenRun {
  GoldenCase golden;
  std::string path;
};

std::vector<GoldenRun> all_runs() {
  std::vector<GoldenRun> runs;
  try {
    for (const GoldenCase& c : load_golden_cases(kTolerances)) {
      for (const std::string& p : c.paths) runs.push_back({c, p});
    }
  } catch (const Error& e) {
    // Reported by the test below rather than crashing test discovery.
    std::fprintf(stderr, "%s\n", e.format().c_str());
  }
  return runs;
}

std::string summary(const FrameDiff& d) {
  std::ostringstream s;
  s << "|dZ| max " << d.abs_dz.max << " p99 " << d.abs_dz.p99 << " (" << d.common_hits
    << " common hits), hit mismatches " << d.hit_mismatches << " (" << d.only_a << " only render, "
    << d.only_b << " only golden), RGB RMSE " << d.rgb_rmse << ", max " << d.rgb_max_abs
    << ", normal angle max " << d.normal_angle_deg.max << " deg";
  return s.str();
}

// Options the golden was rendered with that the scene no longer has: the golden is stale.
std::string stale_options(const Plan& plan, const Frame& golden) {
  std::string out;
  for (const auto& [key, value] : plan.options()) {
    auto it = golden.metadata.find(key);
    if (it != golden.metadata.end() && it->second != value) {
      out += (out.empty() ? "" : "; ") + key + ": golden " + it->second + ", scene " + value;
    }
  }
  return out;
}

std::string write_failure_pictures(const Frame& render, const Frame& golden,
                                   const std::string& stem) {
  const std::filesystem::path dir(ISOTRACE_GOLDEN_FAILURE_DIR);
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / stem).string();
  const HeatmapFiles files = write_heatmaps(render, golden, prefix);
  write_exr(render, prefix + "-render.exr");
  write_png(render, prefix + "-render.png");
  return files.colour + ", " + files.depth + ", " + files.hit_mask + " (render: " + prefix +
         "-render.png)";
}

// Names the case in gtest's messages instead of dumping the struct's bytes.
void PrintTo(const GoldenRun& run, std::ostream* os) {
  *os << run.golden.name << "/" << run.path;
}

class GoldenImage : public ::testing::TestWithParam<GoldenRun> {};

TEST(GoldenImageFile, ToleranceFileListsThePosterScenesAndTheSecondaryRayExamples) {
  const std::vector<GoldenCase> cases = load_golden_cases(kTolerances);
  EXPECT_EQ(cases.size(), 5u);
  for (const GoldenCase& c : cases) {
    EXPECT_TRUE(std::filesystem::exists(c.scene)) << c.scene;
    EXPECT_TRUE(std::filesystem::exists("tests/golden/" + c.name + ".exr")) << c.name;
  }
}

TEST_P(GoldenImage, RenderMatchesTheStoredGoldenWithinTolerance) {
  const GoldenRun& run = GetParam();
  const GoldenCase& c = run.golden;
  // A path this machine cannot run (no GPU, no GL 4.5) is skipped with its reason, so the
  // same tolerance file serves CI and the GPU host.
  const PathOptions options;
  if (auto why = unavailable_reason(run.path, options)) {
    GTEST_SKIP() << "path '" << run.path << "' cannot run here: " << *why;
  }
  std::unique_ptr<Path> path = make_path(run.path, options);

  Scene scene = load_scene(c.scene);
  Overrides size;
  size.width = c.width;
  size.height = c.height;
  apply_overrides(scene, size);
  const Plan plan = make_plan(scene);
  const Frame render = path->render(plan, RenderRequest{}).frame;
  const Frame golden = read_exr("tests/golden/" + c.name + ".exr");
  ASSERT_EQ(render.width, golden.width) << "golden size differs: regenerate it";
  ASSERT_EQ(render.height, golden.height) << "golden size differs: regenerate it";

  const FrameDiff d = diff_frames(render, golden);
  const Tolerance& tol = c.tolerance_for(run.path);
  std::printf("[golden] %s/%s: %s\n", c.name.c_str(), run.path.c_str(), summary(d).c_str());

  const bool dz_ok = d.abs_dz.n == 0 || d.abs_dz.max <= tol.max_abs_dz;
  const bool mask_ok = d.hit_mismatches <= tol.max_hit_mismatches;
  const bool rgb_ok = d.rgb_rmse <= tol.max_rgb_rmse;
  if (dz_ok && mask_ok && rgb_ok) return;

  std::string where;
  try {
    where = write_failure_pictures(render, golden, c.name + "-" + run.path);
  } catch (const Error& e) {
    where = "(heatmaps could not be written: " + e.format() + ")";
  }
  const std::string stale = stale_options(plan, golden);
  EXPECT_TRUE(dz_ok) << "max |dZ| " << d.abs_dz.max << " > " << tol.max_abs_dz;
  EXPECT_TRUE(mask_ok) << "hit mismatches " << d.hit_mismatches << " > " << tol.max_hit_mismatches;
  EXPECT_TRUE(rgb_ok) << "RGB RMSE " << d.rgb_rmse << " > " << tol.max_rgb_rmse;
  ADD_FAILURE() << c.name << " rendered by " << run.path << " differs from tests/golden/" << c.name
                << ".exr: " << summary(d) << "\nheatmaps: " << where
                << (stale.empty() ? ""
                                  : "\nthe golden was rendered with other options (" + stale +
                                        "): regenerate with scripts/regen-golden.sh if intended");
}

INSTANTIATE_TEST_SUITE_P(PosterScenes, GoldenImage, ::testing::ValuesIn(all_runs()),
                         [](const ::testing::TestParamInfo<GoldenRun>& info) {
                           std::string name = info.param.golden.name + "_" + info.param.path;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GoldenImage);

}  // namespace
}  // namespace isotrace::golden
