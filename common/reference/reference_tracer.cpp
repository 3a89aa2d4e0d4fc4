#include "common/reference/reference_tracer.h"

#include <algorithm>
#include <limits>

#include "common/device_scene.h"
#include "common/march/geometry.h"

namespace isotrace::reference {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<double, 3> arr(core::Vec3d v) {
  return {v.x, v.y, v.z};
}

std::array<double, 3> unit(std::array<double, 3> g) {
  const core::Vec3d n = core::normalize(core::Vec3d{g[0], g[1], g[2]});
  return {n.x, n.y, n.z};
}

double bounds_diameter(const Bounds& b) {
  if (b.kind == Bounds::Kind::sphere) return 2.0 * b.radius;
  const core::Vec3d e{b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]};
  return core::length(e);
}

}  // namespace

// The reference certifies the surfaces as the paths evaluate them: in their frames (the plan's
// programs read coordinates relative to frame_origin, docs/design.md "Local frames"), in
// double. The ray keeps its scene coordinates and its t; only its origin is moved into the
// frame, o - frame_origin, which is exact for the float-rounded eye and frame origin the
// plan holds (two floats differ by a double exactly) and rounds by an ulp of double otherwise.
struct ReferenceTracer::Implicit {
  RayFunction fn;
  double tolerance;
};

ReferenceTracer::ReferenceTracer(const Plan& plan, const ReferenceOptions& options)
    : options_(options), scene_(make_scene_data<double>(plan)) {
  for (const Param& p : plan.params) params_.push_back(p.value);
  implicit_.resize(plan.surfaces.size());
  for (size_t k = 0; k < plan.surfaces.size(); ++k) {
    const PlannedSurface& s = plan.surfaces[k];
    if (s.surface.kind != Surface::Kind::implicit) continue;
    const double tol = options_.relative_tolerance * bounds_diameter(s.surface.bounds);
    implicit_[k] = std::make_unique<Implicit>(Implicit{RayFunction(s.code, params_.data()), tol});
  }
}

ReferenceTracer::~ReferenceTracer() = default;

core::Ray<double> ReferenceTracer::pixel_ray(int i, int j) const {
  return core::primary_ray(scene_.camera, scene_.width, scene_.height, i, j);
}

RayRoot ReferenceTracer::trace(const core::Ray<double>& ray) {
  const core::Vec3d o = ray.origin, d = ray.dir;
  RayRoot out;
  double t_root = kInf, t_doubt = kInf;
  int doubt_surface = -1;
  auto take_root = [&](double t, double lo, double hi, int k, std::array<double, 3> n) {
    t_root = t;
    out.t = t;
    out.t_lo = lo;
    out.t_hi = hi;
    out.surface = k;
    out.normal = n;
  };
  // Closed-form surfaces first: they are cheap, and their t shortens every implicit search.
  for (int k = 0; k < scene_.surface_count; ++k) {
    const core::SurfaceData<double>& s = scene_.surfaces[k];
    if (s.kind == core::kSurfaceSphere) {
      const double t = core::intersect_sphere(o, d, s.center, s.radius, 0.0);
      if (t < t_root) take_root(t, t, t, k, arr(core::normalize(core::along(o, d, t) - s.center)));
    } else if (s.kind == core::kSurfacePlane) {
      const double t = core::intersect_plane(o, d, s.normal, s.offset, 0.0);
      if (t < t_root) take_root(t, t, t, k, arr(s.normal));
    }
  }
  for (int k = 0; k < scene_.surface_count; ++k) {
    if (!implicit_[k]) continue;
    const core::Span<double> span = core::clip_to_bounds(scene_.surfaces[k], o, d);
    const double end = std::min({span.t1, t_root, t_doubt});
    if (span.empty() || span.t0 > end) continue;
    if (out.evaluations >= options_.max_evaluations) {  // nothing left to search it with
      if (span.t0 < t_doubt) {
        t_doubt = span.t0;
        doubt_surface = k;
      }
      continue;
    }
    Implicit& im = *implicit_[k];
    im.fn.set_ray(arr(o - scene_.surfaces[k].frame_origin), arr(d));
    im.fn.reset_evaluations();
    const RootSearchResult r =
        first_root(im.fn, span.t0, end, {im.tolerance, options_.max_evaluations - out.evaluations});
    if (r.status == RootStatus::root) {
      const double t = 0.5 * r.t_lo + 0.5 * r.t_hi;
      take_root(t, r.t_lo, r.t_hi, k, unit(im.fn.gradient(t)));
    } else if (r.status == RootStatus::uncertain && r.t_lo < t_doubt) {
      t_doubt = r.t_lo;
      doubt_surface = k;
    }
    out.evaluations += im.fn.evaluations();
  }
  if (t_doubt < t_root) {  // a root of some surface may come before the nearest certified one
    out.status = RootStatus::uncertain;
    out.t = out.t_lo = t_doubt;
    out.t_hi = t_root;
    out.surface = doubt_surface;
    out.normal = {0, 0, 0};
  } else {
    out.status = t_root < kInf ? RootStatus::root : RootStatus::none;
  }
  return out;
}

RootStatus ReferenceTracer::probe(const core::Ray<double>& ray, double t_lo, double t_hi) {
  const core::Vec3d o = ray.origin, d = ray.dir;
  bool doubt = false;
  for (int k = 0; k < scene_.surface_count; ++k) {
    const core::SurfaceData<double>& s = scene_.surfaces[k];
    if (s.kind == core::kSurfaceSphere) {
      const core::Span<double> r = core::sphere_roots(o, d, s.center, s.radius);
      if (!r.empty() && ((t_lo <= r.t0 && r.t0 <= t_hi) || (t_lo <= r.t1 && r.t1 <= t_hi)))
        return RootStatus::root;
    } else if (s.kind == core::kSurfacePlane) {
      if (core::intersect_plane(o, d, s.normal, s.offset, t_lo) <= t_hi) return RootStatus::root;
    } else if (implicit_[k]) {
      const core::Span<double> span = core::clip_to_bounds(s, o, d);
      const double a = std::max(span.t0, t_lo), b = std::min(span.t1, t_hi);
      if (span.empty() || a > b) continue;
      Implicit& im = *implicit_[k];
      im.fn.set_ray(arr(o - s.frame_origin), arr(d));
      im.fn.reset_evaluations();
      const RootSearchResult r = first_root(im.fn, a, b, {im.tolerance, options_.max_evaluations});
      if (r.status == RootStatus::root) return RootStatus::root;
      doubt = doubt || r.status == RootStatus::uncertain;
    }
  }
  return doubt ? RootStatus::uncertain : RootStatus::none;
}

}  // namespace isotrace::reference
