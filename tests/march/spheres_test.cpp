// The analytic spheres of the poster's figure a against the textbook quadratic in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/cpu/cpu_render.h"
#include "common/cpu/cpu_tracer.h"
#include "march_support.h"

namespace isotrace {
namespace {

// The nearest t >= 0 over all spheres of the plan, or +inf, for the given ray.
template <class R>
long double nearest_sphere(const Plan& plan, const core::Ray<R>& ray) {
  long double best = std::numeric_limits<long double>::infinity();
  const long double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const long double d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  for (const PlannedSurface& ps : plan.surfaces) {
    const Surface& s = ps.surface;
    long double oc[3], a = 0, b = 0, c = -(long double)s.radius * s.radius;
    for (int n = 0; n < 3; ++n) {
      oc[n] = o[n] - s.center[n];
      a += d[n] * d[n];
      b += oc[n] * d[n];
      c += oc[n] * oc[n];
    }
    const long double disc = b * b - a * c;
    if (disc < 0) continue;
    const long double t0 = (-b - std::sqrt(disc)) / a, t1 = (-b + std::sqrt(disc)) / a;
    const long double t = t0 >= 0 ? t0 : t1;
    if (t >= 0 && t < best) best = t;
  }
  return best;
}

struct Agreement {
  long hits = 0, mask_mismatches = 0, over_1e6 = 0;
  double worst_dt = 0, worst_normal = 0;
};

template <class R>
Agreement compare_with_quadratic(const Plan& plan) {
  const Frame frame = render_frame<R>(plan, {});
  const CpuTracer<R> tracer(plan);
  Agreement a;
  for (int j = 0; j < frame.height; ++j) {
    for (int i = 0; i < frame.width; ++i) {
      const size_t k = frame.index(i, j);
      const core::Ray<R> ray = tracer.primary_ray(i, j);
      const long double t = nearest_sphere(plan, ray);
      const bool expect_hit = std::isfinite(t);
      if (expect_hit != frame.hit(k)) {
        ++a.mask_mismatches;
        continue;
      }
      if (!expect_hit) continue;
      ++a.hits;
      const double dt = std::fabs(double(frame.z[k]) - double(t));
      a.worst_dt = std::fmax(a.worst_dt, dt);
      if (dt > 1e-6) ++a.over_1e6;
      const double len = std::sqrt(frame.nx[k] * frame.nx[k] + frame.ny[k] * frame.ny[k] +
                                   frame.nz[k] * frame.nz[k]);
      a.worst_normal = std::fmax(a.worst_normal, std::fabs(len - 1.0));
    }
  }
  return a;
}

TEST(Spheres, DoubleMarchMatchesTheAnalyticTWithinE6) {
  const Plan plan = make_plan(test::poster_scene("three-spheres", 320, 180));
  const Agreement a = compare_with_quadratic<double>(plan);
  std::printf("three spheres, R = double: %ld hits, max |dt| %.3g\n", a.hits, a.worst_dt);
  EXPECT_GT(a.hits, 320 * 180 / 8);
  EXPECT_EQ(a.mask_mismatches, 0);
  // Marched in double; what remains is the rounding of Z to float (t < 8: half an ulp < 4.8e-7).
  EXPECT_LE(a.worst_dt, 1e-6);
  EXPECT_LE(a.worst_normal, 1e-6);
}

TEST(Spheres, FloatPathMatchesTheAnalyticTWithinE6OnNearlyEveryHit) {
  // The cpu path as shipped: the stable float quadratic of geometry.h on the float ray,
  // against the textbook quadratic in long double on that same ray. Near a silhouette t is
  // ill-conditioned (dt grows like 1 / sqrt(discriminant)), so float cannot hold 1e-6 there
  // whatever the formula: only the double instantiation does (the test above).
  const Plan plan = make_plan(test::poster_scene("three-spheres", 320, 180));
  const Agreement a = compare_with_quadratic<float>(plan);
  std::printf(
      "three spheres, R = float: %ld hits, max |dt| %.3g, %ld over 1e-6, %ld mask "
      "mismatches\n",
      a.hits, a.worst_dt, a.over_1e6, a.mask_mismatches);
  EXPECT_EQ(a.mask_mismatches, 0);
  // Measured: 401 of 29218 hits (1.4 %) over 1e-6, max 7.5e-6 (the float rounding of
  // b = dot(eye - centre, dir) at |b| ~ 6 is itself ~5e-7).
  EXPECT_LE(a.over_1e6, a.hits / 50) << "more than 2 % of the hits off by over 1e-6";
  EXPECT_LE(a.worst_dt, 2e-5);
  EXPECT_LE(a.worst_normal, 1e-6);
}

}  // namespace
}  // namespace isotrace
