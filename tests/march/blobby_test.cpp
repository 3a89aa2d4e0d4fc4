// The poster's blobby (figure c) at step 0.5: what each configuration shades, against a
// fine-step double march as the reference for "the first root of the ray".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/cpu/cpu_render.h"
#include "common/cpu/cpu_tracer.h"
#include "march_support.h"

namespace isotrace {
namespace {

struct Tally {
  long hits = 0;
  long invalid = 0;          // invalid roots flagged (rays may flag several)
  long shaded_off_root = 0;  // hits where f does not vanish: an invalid root shaded as surface
  long missed = 0;           // the reference hits, the path does not
  long false_hits = 0;       // the path hits, the reference does not
  long wrong_root = 0;       // both hit, more than 1e-3 apart (a later or earlier root)
  double worst_dt = 0;       // over hits that agree
};

Tally tally(const Frame& frame, const Frame& reference) {
  Tally t;
  for (size_t k = 0; k < frame.pixel_count(); ++k) {
    t.invalid += frame.invalid[k];
    const bool hit = frame.hit(k), ref = reference.hit(k);
    if (hit) ++t.hits;
    if (hit && !ref) ++t.false_hits;
    if (!hit && ref) ++t.missed;
    if (hit && ref) {
      const double dt = std::fabs(double(frame.z[k]) - double(reference.z[k]));
      if (dt > 1e-3)
        ++t.wrong_root;
      else
        t.worst_dt = std::fmax(t.worst_dt, dt);
    }
  }
  return t;
}

// Distance-like residual |f| / |grad f| at the hit of pixel k, in double on the double ray.
double residual(const ExprSurfaces<double>& s, const CpuTracer<double>& tracer, int i, int j,
                double t) {
  const core::Ray<double> ray = tracer.primary_ray(i, j);
  const core::Vec3d p = core::along(ray.origin, ray.dir, t);
  return std::fabs(s.f(0, p)) / core::length(s.grad(0, p));
}

void print(const char* name, const Tally& t) {
  std::printf(
      "blobby %-18s: %5ld hits, %ld invalid flagged, %ld shaded off a root, vs reference: "
      "%ld missed, %ld false hits, %ld wrong roots, max |dt| %.2g\n",
      name, t.hits, t.invalid, t.shaded_off_root, t.missed, t.false_hits, t.wrong_root, t.worst_dt);
}

}  // namespace

TEST(Blobby, TaylorRiddersAtStepHalfShadesNoInvalidRootAndSignBisectionIsReported) {
  const Scene scene = test::poster_scene("blobby", 160, 90);
  ASSERT_EQ(scene.march.step, 0.5);

  Scene fine = test::with_methods(scene, IntervalTest::taylor, Refiner::ridders);
  fine.march.step = 0.01;
  fine.march.tolerance = 1e-9;
  fine.march.max_refine = 100;
  const Plan fine_plan = make_plan(fine);
  const Frame reference = render_frame<double>(fine_plan, {});

  const struct {
    const char* name;
    IntervalTest test;
    Refiner refine;
  } configs[] = {{"taylor + ridders", IntervalTest::taylor, Refiner::ridders},
                 {"sign + bisection", IntervalTest::sign, Refiner::bisection}};
  for (const auto& c : configs) {
    const Plan plan = make_plan(test::with_methods(scene, c.test, c.refine));
    const Frame frame = render_frame<float>(plan, {});
    Tally t = tally(frame, reference);
    const ExprSurfaces<double> surfaces(plan);
    const CpuTracer<double> tracer(plan);
    for (int j = 0; j < frame.height; ++j)
      for (int i = 0; i < frame.width; ++i) {
        const size_t k = frame.index(i, j);
        if (frame.hit(k) && residual(surfaces, tracer, i, j, frame.z[k]) > 1e-3)
          ++t.shaded_off_root;
      }
    print(c.name, t);
    if (c.test == IntervalTest::taylor) {
      EXPECT_EQ(t.shaded_off_root, 0);
      EXPECT_EQ(t.invalid, 0) << "a smooth f has no pole or jump: nothing to flag";
      EXPECT_EQ(t.wrong_root, 0);
      EXPECT_LE(t.missed + t.false_hits, long(frame.pixel_count() / 200));
    }
  }
}

}  // namespace isotrace
