// Closed-form ray geometry: the analytic sphere and plane, and the clipping of a ray to the
// bounds (sphere or box) of an implicit surface.
#pragma once

#include "common/march/camera.h"

namespace isotrace::core {

// A parameter range [t0, t1] of a ray; empty when !(t0 <= t1).
template <class R>
struct Span {
  R t0;
  R t1;
  ISOTRACE_HD bool empty() const { return !(t0 <= t1); }
};

// Both roots of |o + t d - c|^2 = r^2 for unit d, near one first; empty when the line misses.
// The discriminant is r^2 - |oc_perp|^2 rather than b^2 - c, and the second root is c / q
// (Ray Tracing Gems, ch. 7): b^2 - c cancels catastrophically in float for a small or distant
// sphere, and -b + sqrt(disc) cancels for the near root.
template <class R>
ISOTRACE_HD inline Span<R> sphere_roots(Vec3<R> o, Vec3<R> d, Vec3<R> center, R radius) {
  const Vec3<R> oc = o - center;
  const R b = dot(oc, d);
  const Vec3<R> perp = oc - b * d;
  const R disc = radius * radius - dot(perp, perp);
  if (!(disc >= R(0))) return Span<R>{R(1), R(0)};
  const R c = dot(oc, oc) - radius * radius;
  const R q = -b - (b >= R(0) ? R(1) : R(-1)) * core_sqrt(disc);
  if (q == R(0)) return Span<R>{R(0), R(0)};  // grazing exactly at the origin
  const R r1 = c / q;
  const R r2 = q;
  return Span<R>{core_min(r1, r2), core_max(r1, r2)};
}

// The first t >= t_min where the ray meets the sphere, or +inf.
template <class R>
ISOTRACE_HD inline R intersect_sphere(Vec3<R> o, Vec3<R> d, Vec3<R> center, R radius, R t_min) {
  const Span<R> s = sphere_roots(o, d, center, radius);
  if (s.empty()) return infinity<R>();
  if (s.t0 >= t_min) return s.t0;
  if (s.t1 >= t_min) return s.t1;
  return infinity<R>();
}

// The t >= t_min where the ray meets dot(n, p) = offset, or +inf (also for a parallel ray).
template <class R>
ISOTRACE_HD inline R intersect_plane(Vec3<R> o, Vec3<R> d, Vec3<R> n, R offset, R t_min) {
  const R denom = dot(n, d);
  if (denom == R(0)) return infinity<R>();
  const R t = (offset - dot(n, o)) / denom;
  return t >= t_min ? t : infinity<R>();
}

// The part t >= t_min of the ray inside a bounding sphere.
template <class R>
ISOTRACE_HD inline Span<R> clip_sphere_from(Vec3<R> o, Vec3<R> d, Vec3<R> center, R radius,
                                            R t_min) {
  Span<R> s = sphere_roots(o, d, center, radius);
  if (s.empty() || s.t1 < t_min) return Span<R>{R(1), R(0)};
  s.t0 = core_max(s.t0, t_min);
  return s;
}

// The part t >= 0 of the ray inside a bounding sphere.
template <class R>
ISOTRACE_HD inline Span<R> clip_sphere(Vec3<R> o, Vec3<R> d, Vec3<R> center, R radius) {
  return clip_sphere_from(o, d, center, radius, R(0));
}

// Slab test of an axis-aligned box for t >= 0. A direction component of exactly zero is
// handled apart: 1/0 would give inf, and 0 * inf = NaN when the origin lies on a slab plane.
template <class R>
ISOTRACE_HD inline bool clip_slab(R o, R d, R lo, R hi, Span<R>& s) {
  if (d == R(0)) return o >= lo && o <= hi;
  const R inv = R(1) / d;
  const R ta = (lo - o) * inv;
  const R tb = (hi - o) * inv;
  s.t0 = core_max(s.t0, core_min(ta, tb));
  s.t1 = core_min(s.t1, core_max(ta, tb));
  return true;
}

// The part t >= t_min of the ray inside an axis-aligned box.
template <class R>
ISOTRACE_HD inline Span<R> clip_box_from(Vec3<R> o, Vec3<R> d, Vec3<R> lo, Vec3<R> hi, R t_min) {
  Span<R> s{t_min, infinity<R>()};
  const Span<R> none{R(1), R(0)};
  if (!clip_slab(o.x, d.x, lo.x, hi.x, s)) return none;
  if (!clip_slab(o.y, d.y, lo.y, hi.y, s)) return none;
  if (!clip_slab(o.z, d.z, lo.z, hi.z, s)) return none;
  return s;
}

template <class R>
ISOTRACE_HD inline Span<R> clip_box(Vec3<R> o, Vec3<R> d, Vec3<R> lo, Vec3<R> hi) {
  return clip_box_from(o, d, lo, hi, R(0));
}

template <class R>
ISOTRACE_HD inline Span<R> clip_to_bounds(const SurfaceData<R>& s, Vec3<R> o, Vec3<R> d) {
  if (s.bounds_kind == kBoundsBox) return clip_box(o, d, s.box_min, s.box_max);
  return clip_sphere(o, d, s.bounds_center, s.bounds_radius);
}

// The part t >= t_min of the ray inside the bounds of implicit surface s, for a ray whose
// origin is given in the surface's frame (SurfaceData::frame_origin). The bounds' offsets from
// the frame's origin are differences of nearby floats, exact in the usual case.
template <class R>
ISOTRACE_HD inline Span<R> clip_to_frame_bounds(const SurfaceData<R>& s, Vec3<R> o, Vec3<R> d,
                                                R t_min) {
  if (s.bounds_kind == kBoundsBox)
    return clip_box_from(o, d, s.box_min - s.frame_origin, s.box_max - s.frame_origin, t_min);
  return clip_sphere_from(o, d, s.bounds_center - s.frame_origin, s.bounds_radius, t_min);
}

}  // namespace isotrace::core
