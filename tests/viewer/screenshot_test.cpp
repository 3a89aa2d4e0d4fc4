// `isotrace view --screenshot` under Xvfb with Mesa (llvmpipe through GLX, or EGL with
// --gl-api egl): the real binary, window, panel and all; and the same viewer --offscreen, with no
// display at all, drawing into an EGL pbuffer. The halves are glsl and glsl-compute here (no CUDA
// on CI), or glsl and cpu; each must show the surface, and the two must agree. Skips where
// xvfb-run is missing (window runs) or no EGL device gives GL 4.5 (offscreen runs).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/error.h"
#include "common/image/png.h"
#include "common/scene/scene_loader.h"
#include "compare/report/heatmap.h"
#include "compare/viewer/view_layout.h"
#include "shader_path/gl_context.h"
#include "tests/support/read_text.h"

#include <glad/gl.h>

namespace isotrace::viewer {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 1000, kHeight = 320;  // halves of 320 x 300: quick on two cores

bool have_xvfb_run() {
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

struct ViewerRun {
  Rgb8Image image;  // the screenshot (empty when none was written)
  std::string log;  // what the viewer printed: the expression in effect, times, build errors
  std::string err;  // stderr alone (the end of `log`)
};

// An EGL device that gives GL 4.5 core: what --offscreen needs (empty), or why there is none.
std::string no_egl_device() {
  try {
    gl::create_egl_context(64, 64);
    return "";
  } catch (const Error& e) {
    return "no EGL device for --offscreen: " + e.message();
  }
}

// A 24-bit screen: xvfb-run's default of 8 bits offers no GL visual.
constexpr const char* kUnderXvfb = "xvfb-run -a -s '-screen 0 1280x720x24' ";
// No display at all: the offscreen viewer must not need one.
constexpr const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY ";

// Runs the viewer on `scene` with `flags` (arguments already quoted for the shell), under
// `launcher` (Xvfb, or no display for --offscreen runs); it must exit with `exit_code`.
ViewerRun run_viewer(const std::string& scene, const std::string& flags, const std::string& tag,
                     const std::string& launcher = kUnderXvfb, int exit_code = 0) {
  const fs::path dir = fs::temp_directory_path() / ("isotrace-viewer-test-" + tag);
  fs::create_directories(dir);
  const fs::path png = dir / "view.png", log = dir / "log.txt", err = dir / "err.txt";
  fs::remove(png);
  const std::string command = launcher + "'" ISOTRACE_BINARY "' view '" +
                              std::string(ISOTRACE_SOURCE_DIR) + "/" + scene + "' --window " +
                              std::to_string(kWidth) + "x" + std::to_string(kHeight) + " " + flags +
                              " --screenshot '" + png.string() + "' --frames 4 > '" + log.string() +
                              "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  ViewerRun run;
  run.err = test_support::read_text_file(err);
  run.log = test_support::read_text_file(log) + run.err;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == exit_code) << command << "\n" << run.log;
  EXPECT_TRUE(fs::exists(png)) << run.log;
  std::cout << run.log;
  if (fs::exists(png)) run.image = read_png_rgb8(png.string());
  return run;
}

Rgb8 background_of(const std::string& scene) {
  const Scene s = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/" + scene);
  const Vec3d& b = s.shading.background;
  return {linear_to_srgb8(b[0]), linear_to_srgb8(b[1]), linear_to_srgb8(b[2])};
}

int channel_gap(Rgb8 a, Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// Share of the rectangle's pixels that are not the background (more than 8 codes off).
double surface_share(const Rgb8Image& image, const Rect& r, Rgb8 background) {
  size_t n = 0;
  for (int j = r.y; j < r.y + r.h; ++j)
    for (int i = r.x; i < r.x + r.w; ++i) n += channel_gap(image.at(i, j), background) > 8;
  return double(n) / double(r.w * r.h);
}

struct HalvesAgreement {
  double mean_gap = 0;      // mean over pixels of the largest channel difference, in codes
  double share_over_8 = 0;  // pixels whose largest channel difference exceeds 8 codes
};

HalvesAgreement agreement(const Rgb8Image& image, const Rect& a, const Rect& b) {
  double sum = 0;
  size_t over = 0;
  for (int j = 0; j < a.h; ++j)
    for (int i = 0; i < a.w; ++i) {
      const int gap = channel_gap(image.at(a.x + i, a.y + j), image.at(b.x + i, b.y + j));
      sum += gap;
      over += gap > 8;
    }
  const double n = double(a.w * a.h);
  return {sum / n, double(over) / n};
}

// Checks both halves of a side-by-side screenshot; the share of the left half the surface covers.
double expect_halves_show_the_surface_and_agree(const ViewerRun& run, const std::string& scene,
                                                const std::string& tag) {
  const Rgb8Image& shot = run.image;
  EXPECT_EQ(shot.width, kWidth);
  EXPECT_EQ(shot.height, kHeight);
  if (shot.width != kWidth || shot.height != kHeight) return 0;
  const ViewLayout layout = view_layout(kWidth, kHeight, ViewMode::side_by_side);
  const Rgb8 background = background_of(scene);
  const double left = surface_share(shot, layout.left, background);
  const double right = surface_share(shot, layout.right, background);
  std::cout << tag << ": surface covers " << 100 * left << " % (left), " << 100 * right
            << " % (right)\n";
  EXPECT_GT(left, 0.10);
  EXPECT_GT(right, 0.10);
  // Not a picture of one flat colour other than the background either.
  EXPECT_LT(left, 0.98);
  EXPECT_LT(right, 0.98);
  const HalvesAgreement d = agreement(shot, layout.left, layout.right);
  std::cout << tag << ": halves differ by " << d.mean_gap << " codes on average, "
            << 100 * d.share_over_8 << " % of pixels by more than 8\n";
  EXPECT_LT(d.mean_gap, 0.5);
  EXPECT_LT(d.share_over_8, 0.002);
  return left;
}

constexpr const char* kTorus = "scenes/poster/torus.toml";
constexpr const char* kNoXvfb = "xvfb-run not found (Debian package xvfb): cannot open a window";

TEST(ViewerScreenshot, GlslAndTheRightHandPathBothShowTheTorusAndAgree) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  expect_halves_show_the_surface_and_agree(run_viewer(kTorus, "", "torus"), kTorus, "torus");
}

TEST(ViewerScreenshot, TheCpuPathByHostCopyAgreesWithGlslOnTheBlobby) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  const std::string blobby = "scenes/poster/blobby.toml";
  const ViewerRun run = run_viewer(blobby, "--right cpu", "blobby-cpu");
  EXPECT_NE(run.log.find("right: cpu"), std::string::npos) << run.log;
  expect_halves_show_the_surface_and_agree(run, blobby, "blobby-cpu");
}

TEST(ViewerScreenshot, AnEnteredExpressionRebuildsBothPaths) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  const double torus = expect_halves_show_the_surface_and_agree(
      run_viewer(kTorus, "", "torus-before-edit"), kTorus, "torus-before-edit");
  const ViewerRun run =
      run_viewer(kTorus, "--type-expression 'x^2 + y^2 + z^2 - 0.25'", "sphere-edit");
  EXPECT_NE(run.log.find("f = x^2 + y^2 + z^2 - 0.25"), std::string::npos) << run.log;
  EXPECT_EQ(run.log.find("build error"), std::string::npos) << run.log;
  // A sphere of radius 0.5 covers far less of the picture than the torus (R 1, r 0.4), on both
  // sides alike.
  const double sphere = expect_halves_show_the_surface_and_agree(run, kTorus, "sphere-edit");
  EXPECT_LT(sphere, 0.6 * torus);
}

TEST(ViewerScreenshot, ABadExpressionShowsItsErrorAndKeepsTheLastGoodPicture) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  const double torus = expect_halves_show_the_surface_and_agree(
      run_viewer(kTorus, "", "torus-before-bad-edit"), kTorus, "torus-before-bad-edit");
  const ViewerRun run =
      run_viewer(kTorus, "--type-expression 'x^2 + * y'", "bad-edit", kUnderXvfb, /*exit=*/1);
  EXPECT_NE(run.log.find("build error"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("x^2 + * y\n        ^"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("f = (x^2+y^2+z^2+R^2-r^2)^2"), std::string::npos) << run.log;
  const double kept = expect_halves_show_the_surface_and_agree(run, kTorus, "bad-edit");
  EXPECT_NEAR(kept, torus, 1e-9);  // the very same picture
}

// Without a window no one sees the panel: the refusal reaches stderr as the panel shows it, with
// the caret under its column, and the exit status says the edit was refused (docs/failures.md:
// 1); the screenshot is still written, of the last good picture.
TEST(ViewerScreenshot, ARefusedExpressionOffscreenIsOnStderrAndTheExitStatusButKeepsThePicture) {
  const std::string why = no_egl_device();
  if (!why.empty()) GTEST_SKIP() << why;
  const double torus = expect_halves_show_the_surface_and_agree(
      run_viewer(kTorus, "--offscreen", "torus-offscreen-before-bad-edit", kNoDisplay), kTorus,
      "torus-offscreen-before-bad-edit");
  const ViewerRun run = run_viewer(kTorus, "--offscreen --type-expression 'x^2 + * y'",
                                   "bad-edit-offscreen", kNoDisplay, /*exit=*/1);
  EXPECT_EQ(run.err.rfind("isotrace: --type-expression: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("x^2 + * y\n        ^"), std::string::npos) << run.err;
  // The very text of the panel's build error, which the report prints.
  const std::string shown = "build error (the last good plan stays): ";
  const size_t at = run.log.find(shown);
  ASSERT_NE(at, std::string::npos) << run.log;
  const std::string panel =
      run.log.substr(at + shown.size(), run.log.find("\n        ^", at) - at - shown.size());
  EXPECT_NE(run.err.find(panel), std::string::npos) << panel << "\n" << run.err;
  const double kept = expect_halves_show_the_surface_and_agree(run, kTorus, "bad-edit-offscreen");
  EXPECT_NEAR(kept, torus, 1e-9);  // the very same picture
}

TEST(ViewerScreenshot, TheHitMaskOfAgreeingPathsHasNoPixelOnlyOneHits) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  const Rgb8Image shot = run_viewer(kTorus, "--mode hit-mask", "torus-hitmask").image;
  ASSERT_EQ(shot.width, kWidth);
  const ViewLayout layout = view_layout(kWidth, kHeight, ViewMode::hit_mask);
  // The map fills the picture but its legend strip (which shows a swatch of every class).
  size_t both_hit = 0, only_one = 0;
  for (int j = layout.left.y; j < layout.left.y + layout.left.h - kLegendHeight; ++j)
    for (int i = layout.left.x; i < layout.left.x + layout.left.w; ++i) {
      const Rgb8 c = shot.at(i, j);
      both_hit += channel_gap(c, kHitColours[1]) <= 4;
      only_one += channel_gap(c, kHitColours[2]) <= 4 || channel_gap(c, kHitColours[3]) <= 4;
    }
  const double pixels = double(layout.left.w) * (layout.left.h - kLegendHeight);
  std::cout << "hit mask: both hit " << 100 * both_hit / pixels << " %, one only " << only_one
            << " pixels\n";
  EXPECT_GT(both_hit / pixels, 0.15);
  EXPECT_EQ(only_one, 0u);
}

// The largest channel difference between two pictures over the rectangle, in codes.
int max_gap_between(const Rgb8Image& a, const Rgb8Image& b, const Rect& r) {
  int gap = 0;
  for (int j = r.y; j < r.y + r.h; ++j)
    for (int i = r.x; i < r.x + r.w; ++i) gap = std::max(gap, channel_gap(a.at(i, j), b.at(i, j)));
  return gap;
}

TEST(ViewerScreenshot, OffscreenNeedsNoDisplayAndDrawsWhatTheWindowDraws) {
  const std::string why = no_egl_device();
  if (!why.empty()) GTEST_SKIP() << why;
  const ViewerRun off = run_viewer(kTorus, "--offscreen", "torus-offscreen", kNoDisplay);
  EXPECT_NE(off.log.find("drawn into: offscreen, GL context egl"), std::string::npos) << off.log;
  expect_halves_show_the_surface_and_agree(off, kTorus, "torus-offscreen");
  if (!have_xvfb_run()) GTEST_SKIP() << "offscreen checked; " << kNoXvfb;
  const ViewerRun window = run_viewer(kTorus, "", "torus-window");
  ASSERT_EQ(window.image.width, off.image.width);
  ASSERT_EQ(window.image.height, off.image.height);
  // The same renderer (llvmpipe) behind both: the pictures match to a code (the pbuffer and the
  // window's visual are different formats; about 14 % of pixels round the other way). Only the
  // panel's text may differ more: it names the context.
  const ViewLayout layout = view_layout(kWidth, kHeight, ViewMode::side_by_side);
  EXPECT_LE(max_gap_between(off.image, window.image, layout.left), 1);
  EXPECT_LE(max_gap_between(off.image, window.image, layout.right), 1);
}

TEST(ViewerScreenshot, AWindowWhoseContextComesThroughEglShowsTheSame) {
  if (!have_xvfb_run()) GTEST_SKIP() << kNoXvfb;
  const ViewerRun run = run_viewer(kTorus, "--gl-api egl", "torus-window-egl");
  EXPECT_NE(run.log.find("drawn into: window, GL context glfw-egl"), std::string::npos) << run.log;
  expect_halves_show_the_surface_and_agree(run, kTorus, "torus-window-egl");
}

struct CommandRun {
  bool failed = false;  // exited with a non-zero status
  std::string text;     // stdout and stderr
};

// `isotrace view` on the torus with `flags`, with no display; what it printed and how it ended.
CommandRun run_view_command(const std::string& flags) {
  const std::string command = std::string(kNoDisplay) + "'" ISOTRACE_BINARY "' view '" +
                              ISOTRACE_SOURCE_DIR + "/" + kTorus + "' " + flags + " 2>&1";
  CommandRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {true, "popen failed: " + command};
  char buffer[256];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) run.text.append(buffer, n);
  const int status = pclose(pipe);
  run.failed = !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  return run;
}

TEST(ViewerScreenshot, OffscreenWithoutAScreenshotIsRefusedAtOnce) {
  const CommandRun run = run_view_command("--offscreen");
  EXPECT_TRUE(run.failed) << run.text;
  EXPECT_NE(run.text.find("--offscreen: an offscreen viewer shows nothing: give --screenshot"),
            std::string::npos)
      << run.text;
}

TEST(ViewerScreenshot, ASideThatCannotRenderFailsTheRunAndWritesNoScreenshot) {
  const std::string why = no_egl_device();
  if (!why.empty()) GTEST_SKIP() << why;
  // Pictures taller than this GL's largest texture: both sides fail to render.
  int max_texture = 0;
  {
    const auto context = gl::create_egl_context();
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  }
  ASSERT_GT(max_texture, 0);
  const fs::path png = fs::temp_directory_path() / "isotrace-viewer-test-too-tall.png";
  fs::remove(png);
  const CommandRun run =
      run_view_command("--offscreen --window 400x" + std::to_string(max_texture + 200) +
                       " --screenshot '" + png.string() + "' --frames 1");
  EXPECT_TRUE(run.failed) << run.text;
  EXPECT_NE(run.text.find("exceeds this GL's texture size limit"), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("screenshot not written"), std::string::npos) << run.text;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace isotrace::viewer
