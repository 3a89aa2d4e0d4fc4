// Hard cases of arithmetic rather than sampling: a far object (float coordinates near 1e4) and
// high frequency (bumps within one step). Every method on the cpu path against the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "common/cpu/cpu_path.h"
#include "tests/hard/hard_case.h"
#include "tests/support/read_text.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

Scene scene_text(const std::string& file, const std::string& from, const std::string& to) {
  std::string s =
      test_support::read_text_file(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard/" + file);
  return parse_scene(replaced(s, from, to), file);
}

// far-object.toml (or far-object-1e6.toml) moved back to the origin: the same torus, camera
// and light, `far` nearer.
Scene far_object_at_origin(const std::string& file, const std::string& far) {
  std::string s =
      test_support::read_text_file(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard/" + file);
  s = replaced(s, "(x - " + far + ")", "x");
  s = replaced(s, far.substr(0, far.size() - 1) + "5.0", "5.0");  // the light, 5 units off
  s = replaced(s, far + ".0", "0.0");
  return parse_scene(s, "at-origin-" + file);
}

Scene in_frame(Scene s, SurfaceFrame frame) {
  s.march.frame = frame;
  return s;
}

Scene load_hard(const std::string& file) {
  return load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard/" + file);
}

// In its own frame (the default: docs/design.md "Local frames") the torus at 1e4 or 1e6 is
// evaluated as the torus at the origin is: (x - 1e4)^2 folds to x^2 before any float sees it.
TEST(HardCase, FarObjectInItsOwnFrameHasTheAccuracyOfTheSameTorusAtTheOrigin) {
  for (const auto& [file, far] : {std::pair<std::string, std::string>{"far-object.toml", "10000"},
                                  {"far-object-1e6.toml", "1000000"}}) {
    SCOPED_TRACE(file);
    const HardCase local(load_hard(file), kWidth, kHeight);
    const HardCase near(far_object_at_origin(file, far), kWidth, kHeight);
    ASSERT_EQ(local.scene().camera.eye[0], std::stod(far));
    ASSERT_EQ(near.scene().camera.eye[0], 0.0);
    ASSERT_EQ(local.plan().surfaces[0].frame_origin[0], std::stod(far));
    // The reference certifies the surface in the same frame, in double: the same roots.
    const double roots = double(near.reference_roots());
    EXPECT_NEAR(double(local.reference_roots()), roots, roots * 0.005);
    const double tolerance = local.scene().march.tolerance;
    for (const Method& m : {taylor_bisection(), taylor_ridders(), sign_ridders()}) {
      const Measured at_origin = near.measure(m);
      const Measured far_away = local.measure(m);
      EXPECT_LE(at_origin.accuracy.dt.p99, tolerance);
      EXPECT_LE(far_away.accuracy.dt.p99, tolerance);
      EXPECT_LE(far_away.accuracy.dt.median, 2 * at_origin.accuracy.dt.median + 1e-7);
      EXPECT_EQ(far_away.accuracy.wrong_roots + far_away.accuracy.early_hits, 0u);
      EXPECT_EQ(at_origin.accuracy.wrong_roots + at_origin.accuracy.early_hits, 0u);
      // Hits and misses as at the origin, to the odd silhouette pixel.
      EXPECT_LE(far_away.accuracy.missed_roots + far_away.accuracy.false_hits,
                at_origin.accuracy.missed_roots + at_origin.accuracy.false_hits + 2);
    }
  }
}

// `--frame global` keeps the behaviour before local frames measurable: in the scene's frame x
// carries an absolute error of 0.5 ulp(10000) = 5e-4, and x - 10000 cancels everything else.
TEST(HardCase, FarObjectInTheScenesFrameCarriesTheFloatRoundingOfItsCoordinates) {
  const HardCase far(in_frame(load_hard("far-object.toml"), SurfaceFrame::global), kWidth, kHeight);
  const HardCase near(far_object_at_origin("far-object.toml", "10000"), kWidth, kHeight);
  ASSERT_EQ(far.plan().surfaces[0].frame_origin[0], 0.0);
  // The double-precision reference sees the same torus in both places.
  const double roots = double(near.reference_roots());
  EXPECT_NEAR(double(far.reference_roots()), roots, roots * 0.005);
  EXPECT_LE(far.uncertain(), far.pixels() / 1000) << "only the most tangent silhouette rays";
  const double tolerance = far.scene().march.tolerance;
  const double ulp_1e4 = std::ldexp(1.0, -10);  // float spacing in [8192, 16384)
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured at_origin = near.measure(m);
    const Measured at_1e4 = far.measure(m);
    // At the origin the march tolerance bounds the error; at x = 1e4 the rounding of x does,
    // a hundred times larger, whichever the refiner.
    EXPECT_LE(at_origin.accuracy.dt.p99, tolerance);
    EXPECT_GT(at_1e4.accuracy.dt.median, 5 * tolerance);
    EXPECT_GT(at_1e4.accuracy.dt.median, 20 * at_origin.accuracy.dt.median);
    EXPECT_LE(at_1e4.accuracy.dt.max, 1.5 * ulp_1e4);
    // Beyond 100 x tolerance a hit is no longer told from another root: at 1e4 a few are
    // counted wrong or early; at the origin none.
    EXPECT_EQ(at_origin.accuracy.wrong_roots + at_origin.accuracy.early_hits, 0u);
    EXPECT_GT(at_1e4.accuracy.wrong_roots + at_1e4.accuracy.early_hits, 0u);
    EXPECT_LE(at_1e4.accuracy.wrong_roots + at_1e4.accuracy.early_hits, far.pixels() / 50);
    EXPECT_EQ(at_1e4.accuracy.missed_roots + at_1e4.accuracy.false_hits, 0u);
  }
  // The refiner cannot help: both end at the same error.
  const double bisection = far.measure(taylor_bisection()).accuracy.dt.median;
  const double ridders = far.measure(taylor_ridders()).accuracy.dt.median;
  EXPECT_NEAR(ridders / bisection, 1.0, 0.2);
}

// `--precision double` on the cpu path: the same march in double. In the scene's frame it
// carries x near 1e4 to 1e-12, so it needs no local frame to reach the tolerance; it costs
// the double arithmetic instead (bench --precisions float,double measures what).
TEST(HardCase, DoublePrecisionOnTheCpuPathReachesTheToleranceEvenInTheScenesFrame) {
  const HardCase far(in_frame(load_hard("far-object.toml"), SurfaceFrame::global), kWidth, kHeight);
  CpuRenderOptions options;
  options.threads = 2;
  options.double_precision = true;
  const RenderResult r = CpuPath(options).render(far.plan(), {});
  EXPECT_EQ(r.frame.metadata.at("precision"), "double");
  EXPECT_EQ(r.frame.metadata.at("march.frame"), "global");
  reference::ReferenceOptions ro;
  ro.threads = 2;
  const AccuracyReport a = measure_accuracy(
      r.frame, far.reference(), accuracy_options_for(far.plan()), reference_probe(far.plan(), ro));
  std::printf(
      "  far-object in double, global frame: |dt| median %.3g p99 %.3g, %zu wrong+early, "
      "%zu missed+false\n",
      a.dt.median, a.dt.p99, a.wrong_roots + a.early_hits, a.missed_roots + a.false_hits);
  EXPECT_LE(a.dt.p99, far.scene().march.tolerance);
  EXPECT_EQ(a.wrong_roots + a.early_hits + a.missed_roots + a.false_hits, 0u);
  // And in float, the same frame is a hundred tolerances off (the test above).
  EXPECT_GT(far.measure(taylor_ridders()).accuracy.dt.median, 5 * far.scene().march.tolerance);
}

// far-camera.toml's torus seen from 4 units at 40 degrees, as from 1e5 units at 0.0017: the
// same picture, up to the perspective's slight change.
Scene far_camera_near() {
  Scene s = scene_text("far-camera.toml", "[0.0, 50000.0, 86602.5]", "[0.0, 2.0, 3.4641016]");
  s.camera.fov_y = 40.0;
  return s;
}

// A camera 1e5 units away: in the surface's frame the host places each primary ray at the
// plane through the bounds' centre (in double), and the march starts at the entry, so only
// the float storage of t itself remains: a depth near 1e5 is held to 0.5 ulp = 4e-3, plus as
// much again for the product view_t * |forward + lateral| that t is measured from.
TEST(HardCase, FarCameraInTheSurfacesFrameKeepsOnlyTheFloatStorageOfT) {
  const HardCase local(load_hard("far-camera.toml"), kWidth, kHeight);
  const HardCase global(in_frame(load_hard("far-camera.toml"), SurfaceFrame::global), kWidth,
                        kHeight);
  const HardCase near(far_camera_near(), kWidth, kHeight);
  const double tolerance = local.scene().march.tolerance;
  const double ulp_1e5 = std::ldexp(1.0, -7);  // float spacing in [65536, 131072)
  ASSERT_GT(local.reference_roots(), local.pixels() / 5);
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured at_origin = near.measure(m);
    const Measured framed = local.measure(m);
    const Measured unframed = global.measure(m);
    EXPECT_LE(at_origin.accuracy.dt.p99, tolerance);
    EXPECT_LE(framed.accuracy.dt.max, tolerance + ulp_1e5);
    EXPECT_EQ(framed.accuracy.wrong_roots + framed.accuracy.early_hits, 0u);
    EXPECT_LE(framed.accuracy.missed_roots + framed.accuracy.false_hits, local.pixels() / 500);
    // In the scene's frame the ray near the torus carries the rounding of coordinates near
    // 1e5 as well (eye + t dir, a ulp of dir over 1e5 units): beyond the storage of t.
    EXPECT_GT(unframed.accuracy.dt.p99, ulp_1e5);
    EXPECT_GT(unframed.accuracy.dt.max, 2 * framed.accuracy.dt.max);
  }
}

// Bumps of wavelength 0.157 on a sphere: a step of 0.3 spans two of them near the silhouette.
TEST(HardCase, HighFrequencyBumpsMakeBothTestsSkipRootsUntilTheStepIsBelowTheBumpSpacing) {
  const HardCase c("scenes/hard/high-frequency.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  EXPECT_EQ(c.uncertain(), 0u);
  for (double step : {0.3, 0.1}) {
    const Measured sign = c.measure(sign_bisection(step));
    const Measured taylor = c.measure(taylor_bisection(step));
    // Both step over a bump's first crossing and land on a later one...
    EXPECT_GT(sign.accuracy.wrong_roots, 0u) << step;
    EXPECT_GT(taylor.accuracy.wrong_roots, 0u) << step;
    // ...and the sign test also misses whole bumps the Taylor test's split finds.
    EXPECT_GT(sign.accuracy.missed_roots, 2 * taylor.accuracy.missed_roots) << step;
    EXPECT_LE(sign.accuracy.wrong_roots + sign.accuracy.missed_roots, roots / 20) << step;
  }
  // Below a quarter wavelength (0.039) the Taylor test gets every first root.
  for (const Method& m : {taylor_bisection(0.03), taylor_ridders(0.03)}) {
    const Measured r = c.measure(m);
    EXPECT_EQ(r.accuracy.missed_roots + r.accuracy.wrong_roots + r.accuracy.false_hits, 0u);
  }
  EXPECT_LE(c.measure(sign_bisection(0.03)).accuracy.missed_roots, roots / 200);
}

}  // namespace
}  // namespace isotrace::test
