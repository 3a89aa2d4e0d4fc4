// The validity check on functions whose sign changes are not roots: the poles of tan and the
// jump of floor. Rendered through the cpu path (float), every combination of test and refiner.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/cpu/cpu_render.h"
#include "common/cpu/cpu_tracer.h"
#include "march_support.h"

namespace isotrace {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Methods {
  IntervalTest test;
  Refiner refine;
};
const Methods kAllMethods[] = {{IntervalTest::sign, Refiner::bisection},
                               {IntervalTest::sign, Refiner::ridders},
                               {IntervalTest::taylor, Refiner::bisection},
                               {IntervalTest::taylor, Refiner::ridders}};

// How many points x = offset + k * period lie strictly between a and b.
int lattice_points_between(double a, double b, double offset, double period) {
  if (a > b) std::swap(a, b);
  return int(std::ceil((b - offset) / period) - std::floor((a - offset) / period)) - 1;
}

// The x of the ray's point at t, in double from the float ray the path used.
double x_at(const core::Ray<float>& ray, double t) {
  return double(ray.origin.x) + t * double(ray.dir.x);
}

// tan(x) - 2 over x in [-6, 6]: roots at atan(2) + k pi, poles at pi/2 + k pi, almost four
// periods. The camera looks along -x, so most rays cross a pole (a sign change with no root)
// before their first root, and rays entering through the top and front faces enter every
// phase of the period.
Scene tan_scene() {
  return test::box_scene("tan(x) - 2", {-6.0, -1.0, -1.0}, {6.0, 1.0, 1.0}, {9.0, 2.5, 2.5}, 160,
                         90);
}

TEST(Validity, EveryTanPoleIsFlaggedInvalidAndEveryHitIsOnARealRoot) {
  const double root0 = std::atan(2.0), pole0 = kPi / 2;
  for (const Methods& m : kAllMethods) {
    const Plan plan = make_plan(test::with_methods(tan_scene(), m.test, m.refine));
    const Frame frame = render_frame<float>(plan, {});
    const CpuTracer<float> tracer(plan);
    const core::SurfaceData<float>& box = tracer.scene().surfaces[0];
    long hits = 0, poles = 0, wrong_counts = 0, wrong_roots = 0, passes = 0;
    double worst_x = 0;
    for (int j = 0; j < frame.height; ++j) {
      for (int i = 0; i < frame.width; ++i) {
        const size_t k = frame.index(i, j);
        const core::Ray<float> ray = tracer.primary_ray(i, j);
        const core::Span<float> span =
            core::clip_box(ray.origin, ray.dir, box.box_min, box.box_max);
        if (span.empty()) continue;
        ++passes;
        double t_end = span.t1;
        if (frame.hit(k)) {
          ++hits;
          t_end = frame.z[k];
          // On a real root: x = atan 2 + k pi, to the march tolerance (and float's resolution).
          const double x = x_at(ray, frame.z[k]);
          const double to_root = std::remainder(x - root0, kPi);
          worst_x = std::fmax(worst_x, std::fabs(to_root));
          if (std::fabs(to_root) > 1e-4) ++wrong_roots;
        }
        // Every pole the ray crossed before its hit (or inside the box, if none) is counted.
        const int crossed =
            lattice_points_between(x_at(ray, span.t0), x_at(ray, t_end), pole0, kPi);
        poles += crossed;
        if (int(frame.invalid[k]) != crossed) ++wrong_counts;
      }
    }
    std::printf(
        "tan(x)-2 %-6s + %-9s: %ld rays through the box, %ld hits (worst |x - root| %.2g), "
        "%ld poles crossed, %ld pixels with a wrong invalid count\n",
        m.test == IntervalTest::sign ? "sign" : "taylor",
        m.refine == Refiner::bisection ? "bisection" : "ridders", passes, hits, worst_x, poles,
        wrong_counts);
    EXPECT_GT(hits, passes / 2);
    EXPECT_GT(poles, passes / 4) << "the scene must put poles in front of most hits";
    EXPECT_EQ(wrong_roots, 0);
    EXPECT_EQ(wrong_counts, 0);
  }
}

TEST(Validity, FloorJumpGivesInvalidRootsOnlyAndIsHighlighted) {
  // floor(x) - 0.5 changes sign only at x = 1, by a jump: no root anywhere.
  for (const Methods& m : kAllMethods) {
    const Plan plan =
        make_plan(test::with_methods(test::box_scene("floor(x) - 0.5", {-3.0, -1.0, -1.0},
                                                     {3.0, 1.0, 1.0}, {6.0, 2.0, 2.5}, 160, 90),
                                     m.test, m.refine));
    CpuRenderOptions highlighted;
    highlighted.highlight_invalid = true;
    const Frame frame = render_frame<float>(plan, highlighted);
    const CpuTracer<float> tracer(plan);
    const core::SurfaceData<float>& box = tracer.scene().surfaces[0];
    long hits = 0, invalid = 0, wrong_counts = 0, not_magenta = 0;
    for (int j = 0; j < frame.height; ++j) {
      for (int i = 0; i < frame.width; ++i) {
        const size_t k = frame.index(i, j);
        if (frame.hit(k)) ++hits;
        invalid += frame.invalid[k];
        const core::Ray<float> ray = tracer.primary_ray(i, j);
        const core::Span<float> span =
            core::clip_box(ray.origin, ray.dir, box.box_min, box.box_max);
        const double x0 = span.empty() ? 0.0 : x_at(ray, span.t0);
        const double x1 = span.empty() ? 0.0 : x_at(ray, span.t1);
        const int crossed = std::fmin(x0, x1) < 1.0 && std::fmax(x0, x1) > 1.0 ? 1 : 0;
        if (int(frame.invalid[k]) != crossed) ++wrong_counts;
        const bool magenta = frame.rgba[4 * k] == 1.0f && frame.rgba[4 * k + 1] == 0.0f &&
                             frame.rgba[4 * k + 2] == 1.0f;
        if (magenta != (crossed > 0)) ++not_magenta;
      }
    }
    EXPECT_EQ(hits, 0);
    EXPECT_GT(invalid, long(frame.pixel_count() / 20)) << "the jump must be in view";
    EXPECT_EQ(wrong_counts, 0);
    EXPECT_EQ(not_magenta, 0) << "magenta exactly where a ray met the jump";
  }
}

}  // namespace
}  // namespace isotrace
