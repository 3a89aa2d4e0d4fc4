// ---- core.glsl: the small math, the types and the closed-form geometry of the marching core.
// Mirrors common/march/core_math.h, vec.h, camera.h, geometry.h function for function (same
// names, same order of operations), so that this path computes what the cpu path computes.
// It comes before the surfaces' code and calls none of it.
// The scene is the global `sc` (core::SceneData, declared above by the program's data), read
// as the C++ core reads its argument of that name.

// `real` and `real3` are the march's scalar and vector: float and vec3, or double and dvec3
// under --precision double (the program's first lines #define them; common/codegen/dialect_glsl.cpp).
// A float infinity converts to the double one.
real infinity() { return real(uintBitsToFloat(0x7F800000u)); }

// core_math.h writes is_nan as x != x; GLSL compilers may fold that comparison away, while
// isnan() is specified to survive, so the builtin stands in for it here.
bool is_nan(real x) { return isnan(x); }

// Zero and NaN count as not negative, so a sign change means one end strictly below zero.
bool negative(real x) { return x < 0.0; }
bool sign_change(real fa, real fb) { return negative(fa) != negative(fb); }

// vec.h's dot, written out: the builtin may sum in another order (or fused), which moves
// rays by an ulp and is enough to send a refiner down another branch than the cpu path's.
real dot3(real3 a, real3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A zero (or NaN) vector stays zero instead of becoming NaN (vec.h).
real3 normalize_safe(real3 a) {
  real len = sqrt(dot3(a, a));
  if (!(len > 0.0)) return real3(0.0);
  return a * (1.0 / len);
}

real3 along(real3 o, real3 d, real t) { return real3(o.x + t * d.x, o.y + t * d.y, o.z + t * d.z); }

struct Ray {
  real3 origin;
  real3 dir;  // unit length; t is distance from the origin
  // A primary ray: dir = normalize(forward + lateral), aim_length = |forward + lateral|; what a
  // surface's local frame places the ray by (camera.h). 0 for any other ray.
  real3 lateral;
  real aim_length;
};

// docs/design.md "Camera and pixels": i counts columns from the left, j rows from the top.
Ray primary_ray(CameraData cam, int width, int height, int i, int j) {
  real w = real(width);
  real h = real(height);
  real sx = (2.0 * (real(i) + 0.5) / w - 1.0) * cam.tan_half_fov_y * w / h;
  real sy = (1.0 - 2.0 * (real(j) + 0.5) / h) * cam.tan_half_fov_y;
  real3 aim = cam.forward + sx * cam.right + sy * cam.up;
  return Ray(cam.eye, normalize_safe(aim), sx * cam.right + sy * cam.up, sqrt(dot3(aim, aim)));
}

// A parameter range [t0, t1] of a ray; empty when !(t0 <= t1).
struct Span {
  real t0;
  real t1;
};
bool span_empty(Span s) { return !(s.t0 <= s.t1); }

// Both roots of |o + t d - c|^2 = r^2 for unit d, near one first (geometry.h: the
// discriminant from the perpendicular part, the second root as c / q, to avoid cancellation).
Span sphere_roots(real3 o, real3 d, real3 center, real radius) {
  real3 oc = o - center;
  real b = dot3(oc, d);
  real3 perp = oc - b * d;
  real disc = radius * radius - dot3(perp, perp);
  if (!(disc >= 0.0)) return Span(1.0, 0.0);
  real c = dot3(oc, oc) - radius * radius;
  real q = -b - (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
  if (q == 0.0) return Span(0.0, 0.0);
  real r1 = c / q;
  real r2 = q;
  return Span(min(r1, r2), max(r1, r2));
}

real intersect_sphere(real3 o, real3 d, real3 center, real radius, real t_min) {
  Span s = sphere_roots(o, d, center, radius);
  if (span_empty(s)) return infinity();
  if (s.t0 >= t_min) return s.t0;
  if (s.t1 >= t_min) return s.t1;
  return infinity();
}

real intersect_plane(real3 o, real3 d, real3 n, real offset, real t_min) {
  real denom = dot3(n, d);
  if (denom == 0.0) return infinity();
  real t = (offset - dot3(n, o)) / denom;
  return t >= t_min ? t : infinity();
}

Span clip_sphere_from(real3 o, real3 d, real3 center, real radius, real t_min) {
  Span s = sphere_roots(o, d, center, radius);
  if (span_empty(s) || s.t1 < t_min) return Span(1.0, 0.0);
  s.t0 = max(s.t0, t_min);
  return s;
}

Span clip_sphere(real3 o, real3 d, real3 center, real radius) {
  return clip_sphere_from(o, d, center, radius, 0.0);
}

// A direction component of exactly zero is handled apart: 0 * inf would be NaN.
bool clip_slab(real o, real d, real lo, real hi, inout Span s) {
  if (d == 0.0) return o >= lo && o <= hi;
  real inv = 1.0 / d;
  real ta = (lo - o) * inv;
  real tb = (hi - o) * inv;
  s.t0 = max(s.t0, min(ta, tb));
  s.t1 = min(s.t1, max(ta, tb));
  return true;
}

Span clip_box_from(real3 o, real3 d, real3 lo, real3 hi, real t_min) {
  Span s = Span(t_min, infinity());
  Span none = Span(1.0, 0.0);
  if (!clip_slab(o.x, d.x, lo.x, hi.x, s)) return none;
  if (!clip_slab(o.y, d.y, lo.y, hi.y, s)) return none;
  if (!clip_slab(o.z, d.z, lo.z, hi.z, s)) return none;
  return s;
}

Span clip_box(real3 o, real3 d, real3 lo, real3 hi) { return clip_box_from(o, d, lo, hi, 0.0); }

Span clip_to_bounds(int k, real3 o, real3 d) {
  if (sc.surfaces[k].bounds_kind == kBoundsBox) {
    return clip_box(o, d, sc.surfaces[k].box_min, sc.surfaces[k].box_max);
  }
  return clip_sphere(o, d, sc.surfaces[k].bounds_center, sc.surfaces[k].bounds_radius);
}

// The bounds of surface k for a ray whose origin is in the surface's frame (geometry.h).
Span clip_to_frame_bounds(int k, real3 o, real3 d, real t_min) {
  real3 fo = sc.surfaces[k].frame_origin;
  if (sc.surfaces[k].bounds_kind == kBoundsBox) {
    return clip_box_from(o, d, sc.surfaces[k].box_min - fo, sc.surfaces[k].box_max - fo, t_min);
  }
  return clip_sphere_from(o, d, sc.surfaces[k].bounds_center - fo, sc.surfaces[k].bounds_radius,
                          t_min);
}

// What a ray cost (interval_tests.h): evaluations of f (or its slope, or its interval extension),
// bracket splits, and leaves kept on the suspicion of a tangent root.
struct Tally {
  uint evals;
  uint splits;
  uint uncertain;
};

// One sample of the march (interval_tests.h, count_sample): counted by every program.
void count_sample(inout Tally tally) {
  ++tally.evals;
}

// Evaluations that are not samples (a refiner's, a test's extension over a segment, the ray's
// polynomial): left out by a program that counts the samples alone (interval_tests.h,
// count_evaluations; the floor's counting frame).
void count_evaluations(inout Tally tally, uint n) {
#ifndef ISOTRACE_COUNT_SAMPLES_ONLY
  tally.evals += n;
#endif
}

// f at one point of the ray, and its slope along the ray when the interval test reads it
// (0 otherwise).
struct Sample {
  real t;
  real f;
  real df;
};

// A bracket [lo, hi] across which f changes sign (or both ends 0 once a root was hit exactly).
struct Bracket {
  real lo;
  real hi;
  real f_lo;
  real f_hi;
};

struct Refined {
  Bracket bracket;  // the final bracket
  real t;          // the refiner's estimate of the root, inside the bracket
  int iterations;
};

// Keeps the half of the bracket that still changes sign; a point outside it changes nothing.
// An exact zero collapses the bracket onto that point (refiners.h).
void narrow(inout Bracket br, real p, real fp) {
  if (!(p > br.lo && p < br.hi)) return;
  if (fp == 0.0) {
    br = Bracket(p, p, fp, fp);
  } else if (sign_change(br.f_lo, fp)) {
    br.hi = p;
    br.f_hi = fp;
  } else {
    br.lo = p;
    br.f_lo = fp;
  }
}
