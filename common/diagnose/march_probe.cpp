// A probe of the cpu marcher: a few rays through the same core the cpu path runs, with the
// surfaces wrapped so that every point sample of f is seen. It answers what the frame's own
// channels cannot: were the samples finite, and did the march leave the bounds or stop at
// max_steps inside them. Run only once an image has come back empty (frame_findings.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/cpu/expr_surfaces.h"
#include "common/device_scene.h"
#include "common/diagnose/findings.h"
#include "common/march/march_core.h"
#include "common/march/method_dispatch.h"

namespace isotrace {
namespace {

using V3 = core::Vec3<float>;

// What one ray's march did on one surface.
struct SurfaceTrack {
  long samples = 0;
  long not_finite = 0;
  float max_t = -1;  // the farthest sample along the ray
};

// The core's S parameter: ExprSurfaces<float>, with its point samples recorded per surface.
// The points it sees are in each surface's frame, on the ray from its entry into the bounds
// (march_core.h, entry_ray): `entries` takes them back to the primary ray's t.
struct WatchedSurfaces {
  const ExprSurfaces<float>* inner;
  const std::vector<core::EntryRay<float>>* entries;
  std::vector<SurfaceTrack>* tracks;

  void note(int k, V3 p, float v) const {
    SurfaceTrack& t = (*tracks)[size_t(k)];
    ++t.samples;
    if (!std::isfinite(v)) ++t.not_finite;
    const core::EntryRay<float>& e = (*entries)[size_t(k)];
    t.max_t = std::max(t.max_t, e.t_frame + (e.t_in + core::dot(p - e.ray.origin, e.ray.dir)));
  }
  float f(int k, V3 p) const {
    const float v = inner->f(k, p);
    note(k, p, v);
    return v;
  }
  float f_dfdt(int k, V3 p, V3 d, float& df_dt) const {
    const float v = inner->f_dfdt(k, p, d, df_dt);
    note(k, p, v);
    return v;
  }
  V3 grad(int k, V3 p) const { return inner->grad(k, p); }
  core::Range<float> f_range(int k, V3 o, V3 d, float t0, float t1) const {
    return inner->f_range(k, o, d, t0, t1);
  }
  core::Affine<float> f_affine(int k, V3 o, V3 d, float t0, float t1) const {
    return inner->f_affine(k, o, d, t0, t1);
  }
  core::Range<float> f_slope_range(int k, V3 o, V3 d, float t0, float t1) const {
    return inner->f_slope_range(k, o, d, t0, t1);
  }
  void ray_poly(int k, V3 o, V3 d, core::RayPoly<float>& p) const { inner->ray_poly(k, o, d, p); }
};

}  // namespace

ProbeCounts probe_march(const Plan& plan, int grid) {
  ProbeCounts counts;
  const core::SceneData<float> scene = make_scene_data<float>(plan);
  const ExprSurfaces<float> surfaces(plan);
  std::vector<SurfaceTrack> tracks(plan.surfaces.size());
  std::vector<core::EntryRay<float>> entries;
  for (int gj = 0; gj < grid; ++gj)
    for (int gi = 0; gi < grid; ++gi) {
      const int i = int((gi + 0.5) * plan.image.width / grid);
      const int j = int((gj + 0.5) * plan.image.height / grid);
      const core::Ray<float> ray = core::primary_ray(scene.camera, scene.width, scene.height, i, j);
      tracks.assign(plan.surfaces.size(), SurfaceTrack{});
      entries.clear();
      for (int k = 0; k < scene.surface_count; ++k)
        entries.push_back(core::entry_ray(scene.surfaces[k], ray, core::infinity<float>()));
      const WatchedSurfaces watched{&surfaces, &entries, &tracks};
      const core::Hit<float> hit =
          with_methods(plan.march.test, plan.march.refine, [&]<IntervalTest T, Refiner F>() {
            core::Tally tally{};
            return core::trace_ray<T, F>(scene, watched, ray, core::infinity<float>(), tally);
          });
      ++counts.rays;
      counts.hits += hit.surface >= 0;
      bool in_bounds = false, cut_short = false;
      for (size_t k = 0; k < plan.surfaces.size(); ++k) {
        if (plan.surfaces[k].surface.kind != Surface::Kind::implicit) continue;
        const core::Span<float> span = core::clip_to_bounds(scene.surfaces[k], ray.origin, ray.dir);
        if (span.empty()) continue;
        in_bounds = true;
        const SurfaceTrack& t = tracks[k];
        counts.samples += t.samples;
        counts.samples_not_finite += t.not_finite;
        // A march that ran out of max_steps took at least max_steps + 1 samples and its last
        // one lies short of the bounds' far end; one that crossed them sampled that end.
        const float slack = 1e-3f * (span.t1 - span.t0) + 1e-6f * std::fabs(span.t1);
        if (hit.surface != int(k) && t.samples > plan.march.max_steps && t.max_t < span.t1 - slack)
          cut_short = true;
      }
      counts.rays_in_bounds += in_bounds;
      counts.rays_cut_short += cut_short;
    }
  return counts;
}

}  // namespace isotrace
