// The cpu render of the poster's torus against the first root of each ray's quartic, solved
// independently in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/cpu/cpu_render.h"
#include "common/cpu/cpu_tracer.h"
#include "march_support.h"
#include "quartic_roots.h"

namespace isotrace {
namespace {

// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) on p = o + t d, as a quartic in t. With
// |p|^2 = A t^2 + B t + C0 and x^2 + z^2 = E t^2 + F t + G:
//   (A t^2 + B t + C)^2 - 4 R^2 (E t^2 + F t + G),  C = C0 + R^2 - r^2.
test::Poly torus_quartic(const core::Ray<float>& ray, long double R, long double r) {
  const long double ox = ray.origin.x, oy = ray.origin.y, oz = ray.origin.z;
  const long double dx = ray.dir.x, dy = ray.dir.y, dz = ray.dir.z;
  const long double A = dx * dx + dy * dy + dz * dz;
  const long double B = 2 * (ox * dx + oy * dy + oz * dz);
  const long double C = ox * ox + oy * oy + oz * oz + R * R - r * r;
  const long double E = dx * dx + dz * dz;
  const long double F = 2 * (ox * dx + oz * dz);
  const long double G = ox * ox + oz * oz;
  const long double k = 4 * R * R;
  return {C * C - k * G, 2 * B * C - k * F, B * B + 2 * A * C - k * E, 2 * A * B, A * A};
}

TEST(Torus, CpuRenderAgreesWithTheFirstRootOfEachRaysQuartic) {
  for (Refiner refine : {Refiner::ridders, Refiner::bisection}) {
    Scene scene = test::poster_scene("torus", 160, 90);  // Taylor, step 0.3, as the poster
    scene.march.refine = refine;
    const Plan plan = make_plan(scene);
    ASSERT_EQ(plan.surfaces.size(), 1u);
    const double R = plan.params.at(0).name == "R" ? plan.params[0].value : plan.params[1].value;
    const double r = plan.params.at(0).name == "r" ? plan.params[0].value : plan.params[1].value;

    const Frame frame = render_frame<float>(plan, {});
    const CpuTracer<float> tracer(plan);
    const core::SurfaceData<float>& s = tracer.scene().surfaces[0];
    long hits = 0, mask_mismatches = 0, far = 0;
    double worst_dt = 0;
    for (int j = 0; j < frame.height; ++j) {
      for (int i = 0; i < frame.width; ++i) {
        const size_t k = frame.index(i, j);
        // The very ray the path marched (float origin and direction), solved in long double
        // over the same bounds.
        const core::Ray<float> ray = tracer.primary_ray(i, j);
        const core::Span<float> span =
            core::clip_sphere(ray.origin, ray.dir, s.bounds_center, s.bounds_radius);
        bool expect_hit = false;
        long double t_ref = 0;
        if (!span.empty()) {
          const auto roots = test::real_roots(torus_quartic(ray, R, r), span.t0, span.t1);
          if (!roots.empty()) {
            expect_hit = true;
            t_ref = roots.front();
          }
        }
        if (expect_hit != frame.hit(k)) {
          ++mask_mismatches;
          std::printf("torus mask mismatch at (%d, %d): path %s, quartic %s t = %.7Lf\n", i, j,
                      frame.hit(k) ? "hit" : "miss", expect_hit ? "root" : "none", t_ref);
          continue;
        }
        if (!expect_hit) continue;
        ++hits;
        const double dt = std::fabs(double(frame.z[k]) - double(t_ref));
        worst_dt = std::fmax(worst_dt, dt);
        if (dt > 1e-4) ++far;
      }
    }
    std::printf("torus %s: %ld hits, max |dt| %.3g, %ld mask mismatches\n",
                refine == Refiner::ridders ? "ridders" : "bisection", hits, worst_dt,
                mask_mismatches);
    EXPECT_GT(hits, long(frame.pixel_count() / 5)) << "the torus must fill a good part of the view";
    EXPECT_EQ(mask_mismatches, 0);
    EXPECT_EQ(far, 0) << "max |dt| " << worst_dt;
  }
}

}  // namespace
}  // namespace isotrace
