// The accuracy metrics on frames with known answers, then on the cpu path against the reference.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/cpu/cpu_render.h"
#include "common/reference/reference_render.h"
#include "common/scene/scene_loader.h"
#include "compare/harness/accuracy.h"
#include "cpu_against_reference.h"

namespace isotrace {
namespace {

constexpr float kNone = std::numeric_limits<float>::infinity();

RayRoot root_at(double t) {
  RayRoot r;
  r.status = RootStatus::root;
  r.t = r.t_lo = r.t_hi = t;
  return r;
}

RayRoot with_status(RootStatus s) {
  RayRoot r;
  r.status = s;
  return r;
}

struct Constructed {
  ReferenceImage ref;
  Frame frame;
};

// Ten pixels, one row, one of each case (the comments give the expected class).
Constructed constructed() {
  Constructed c;
  c.ref.width = 10;
  c.ref.height = 1;
  c.frame.resize(10, 1);
  const RayRoot refs[10] = {root_at(2),                          // 0 correct
                            root_at(2),                          // 1 missed
                            with_status(RootStatus::none),       // 2 false hit
                            root_at(2),                          // 3 wrong (later) root
                            root_at(2),                          // 4 early hit
                            with_status(RootStatus::uncertain),  // 5 uncertain
                            with_status(RootStatus::none),       // 6 false hit, invalid shaded
                            root_at(2),                          // 7 correct, invalid flagged
                            root_at(2),                          // 8 wrong, flagged: shaded?
                            with_status(RootStatus::none)};      // 9 nothing
  const float z[10] = {2.0f + 1e-6f, kNone, 3.0f,         2.5f, 1.5f,
                       7.0f,         3.0f,  2.0f + 3e-6f, 4.0f, kNone};
  const uint32_t invalid[10] = {0, 0, 0, 0, 0, 0, 2, 1, 1, 0};
  for (int k = 0; k < 10; ++k) {
    c.ref.pixels.push_back(refs[k]);
    c.frame.z[size_t(k)] = z[k];
    c.frame.invalid[size_t(k)] = invalid[k];
  }
  return c;
}

TEST(Accuracy, ConstructedFrameLandsEveryPixelInItsClass) {
  const Constructed c = constructed();
  const AccuracyReport r = measure_accuracy(c.frame, c.ref);
  EXPECT_EQ(r.pixels, 10u);
  EXPECT_EQ(r.uncertain, 1u);
  EXPECT_EQ(r.compared, 9u);
  EXPECT_EQ(r.reference_roots, 6u);
  EXPECT_EQ(r.path_hits, 7u);  // pixel 5's hit is not counted: its reference is uncertain
  EXPECT_EQ(r.correct_hits, 2u);
  EXPECT_EQ(r.missed_roots, 1u);
  EXPECT_EQ(r.false_hits, 2u);
  EXPECT_EQ(r.early_hits, 1u);
  EXPECT_EQ(r.wrong_roots, 2u);
  EXPECT_EQ(r.invalid_flagged, 3u);
  EXPECT_EQ(r.invalid_roots, 4u);
  // Pixel 6 (a hit where there is no root) and pixel 8 (off the first root, and with no probe
  // nothing says it is a root).
  EXPECT_EQ(r.invalid_shaded, 2u);
  EXPECT_EQ(r.dt.n, 2u);
  const double dt0 = double(2.0f + 1e-6f) - 2.0, dt7 = double(2.0f + 3e-6f) - 2.0;
  // Percentiles interpolate between closest ranks (common/stats).
  EXPECT_DOUBLE_EQ(r.dt.median, 0.5 * (dt0 + dt7));
  EXPECT_DOUBLE_EQ(r.dt.p99, dt0 + 0.99 * (dt7 - dt0));
  EXPECT_DOUBLE_EQ(r.dt.max, dt7);
  EXPECT_DOUBLE_EQ(r.dt.mean, 0.5 * (dt0 + dt7));
}

TEST(Accuracy, ProbeThatFindsALaterRootClearsAFlaggedHitOfBeingInvalidShaded) {
  const Constructed c = constructed();
  int asked = 0;
  const RootProbe probe = [&](size_t k, double lo, double hi) {
    ++asked;
    EXPECT_EQ(k, 8u);  // only the flagged hit after the first root needs asking
    return lo <= 4.0 && 4.0 <= hi ? RootStatus::root : RootStatus::none;
  };
  const AccuracyReport r = measure_accuracy(c.frame, c.ref, {}, probe);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(r.invalid_shaded, 1u);  // pixel 6 only
  EXPECT_EQ(r.wrong_roots, 2u);     // pixel 8 is still a later root than the first
}

TEST(Accuracy, ThresholdIsTheLargerOfTolerancesAndRelativeDepth) {
  AccuracyOptions o;
  o.tolerance = 1e-5;
  EXPECT_DOUBLE_EQ(o.threshold(2.0), 1e-3);    // 100 x tolerance
  EXPECT_DOUBLE_EQ(o.threshold(100.0), 1e-2);  // 1e-4 x t
  ReferenceImage ref;
  ref.width = 2;
  ref.height = 1;
  ref.pixels = {root_at(100.0), root_at(2.0)};
  Frame f(2, 1);
  f.z = {100.005f, 2.005f};
  const AccuracyReport r = measure_accuracy(f, ref, o);
  EXPECT_EQ(r.correct_hits, 1u);  // 5e-3 is within 1e-2 at t = 100
  EXPECT_EQ(r.wrong_roots, 1u);   // but not within 1e-3 at t = 2
}

TEST(Accuracy, FramesOfDifferentSizesAreAnError) {
  ReferenceImage ref;
  ref.width = 2;
  ref.height = 2;
  ref.pixels.resize(4);
  EXPECT_THROW(measure_accuracy(Frame(3, 2), ref), Error);
}

Plan small_plan(const std::string& scene_file, int w, int h) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/" + scene_file);
  scene.image = {w, h};
  return make_plan(scene);
}

TEST(Accuracy, ReferenceAgainstItselfHasOnlyTheRoundingOfFloatDepth) {
  const Plan plan = small_plan("scenes/poster/torus.toml", 64, 36);
  const ReferenceImage ref = render_reference(plan, {1e-10, 100000, 2});
  const AccuracyReport r =
      measure_accuracy(reference_frame(plan, ref), ref, accuracy_options_for(plan));
  EXPECT_EQ(r.correct_hits, ref.count(RootStatus::root));
  EXPECT_EQ(r.missed_roots + r.false_hits + r.wrong_roots + r.early_hits, 0u);
  EXPECT_LE(r.dt.max, 1e-6);  // float(t) for t < 8
  EXPECT_GT(r.dt.max, 0.0);
}

// The cpu path (the marcher in float) measured by the reference on the poster's torus:
// the error figures the reports will carry, asserted where they must hold.
TEST(Accuracy, CpuPathOnThePosterTorusMissesAlmostNothingAndShadesNoInvalidRoot) {
  const Plan plan = small_plan("scenes/poster/torus.toml", 160, 90);
  const AccuracyReport r = test_support::cpu_against_reference(plan);
  std::printf(
      "cpu vs reference, torus 160x90: %zu correct, %zu missed, %zu false, %zu early, "
      "%zu wrong, %zu uncertain; |dt| median %.3g p99 %.3g max %.3g; invalid %zu "
      "flagged %zu shaded\n",
      r.correct_hits, r.missed_roots, r.false_hits, r.early_hits, r.wrong_roots, r.uncertain,
      r.dt.median, r.dt.p99, r.dt.max, r.invalid_flagged, r.invalid_shaded);
  EXPECT_EQ(r.invalid_shaded, 0u);
  EXPECT_LE(r.missed_roots + r.false_hits + r.wrong_roots + r.early_hits, r.compared / 1000);
  EXPECT_LE(r.dt.median, plan.march.tolerance);
}

TEST(Accuracy, HookRendersTheReferenceOnceForAllMarchOptionsOfAScene) {
  Plan plan = small_plan("scenes/poster/torus.toml", 48, 27);
  const ReferenceAccuracyHook hook = reference_accuracy_hook({1e-10, 100000, 2});
  CpuRenderOptions cpu;
  cpu.threads = 2;
  const Frame frame = render_frame<float>(plan, cpu);
  const auto first = hook(plan, frame);
  EXPECT_GT(first.at("reference.ms"), 0.0);
  const ReferenceImage ref = render_reference(plan, {1e-10, 100000, 2});
  const auto direct = accuracy_fields(measure_accuracy(frame, ref, accuracy_options_for(plan)));
  for (const auto& [name, value] : direct) EXPECT_EQ(first.at(name), value) << name;
  // Another step and test: same geometry, so the cached reference serves.
  plan.march.step = 0.1;
  plan.march.test = IntervalTest::sign;
  const auto second = hook(plan, render_frame<float>(plan, cpu));
  EXPECT_EQ(second.at("reference.ms"), 0.0);
  EXPECT_EQ(second.at("reference_roots"), first.at("reference_roots"));
  // Another size is another geometry.
  plan.image = {40, 20};
  EXPECT_GT(hook(plan, render_frame<float>(plan, cpu)).at("reference.ms"), 0.0);
}

}  // namespace
}  // namespace isotrace
