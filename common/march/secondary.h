// Secondary rays: reflection and refraction at a hit, traced with the same interval test and
// refiner as the primary ray (docs/design.md "Secondary rays and supersampling"). Only
// programs for scenes with a reflective or refractive material (or supersampling) hold this
// code; the GLSL twin is common/march/glsl/secondary.glsl, spliced in on the same condition.
//
// A pixel's rays form a tree: each hit may send one reflected and one refracted ray on, at most
// max_bounces deep. No recursion: the tree is walked depth-first with an explicit stack of the
// rays still to trace, which never holds more than max_bounces + 1 of them, and the walk takes
// at most 2^(max_bounces + 1) - 1 rays. Each ray carries the weight its colour counts with; a
// hit adds weight * w_local * (its local shading, shade_hit) and hands w_reflect and w_refract
// on, with w_local + w_reflect + w_refract <= 1, so the colour never leaves the range of the
// local shading and the background. A ray the bounce cap stops gets the background colour.
#pragma once

#include "common/march/extra_rays.h"
#include "common/march/march_core.h"

namespace isotrace::core {

// The bounce stack's capacity less one: the core's cap, unless the includer compiles for one
// plan (ISOTRACE_BOUNCE_STACK_DEPTH: the plan's max_bounces, 0 for a supersampled scene
// without secondary rays).
#ifdef ISOTRACE_BOUNCE_STACK_DEPTH
constexpr int kBounceStackDepth = ISOTRACE_BOUNCE_STACK_DEPTH;
static_assert(kBounceStackDepth >= 0 && kBounceStackDepth <= kMaxBounces,
              "ISOTRACE_BOUNCE_STACK_DEPTH must lie in [0, kMaxBounces]");
#else
constexpr int kBounceStackDepth = kMaxBounces;
#endif

// Schlick's approximation of the Fresnel reflectance for a ray meeting a surface of index
// `ior` in air, `cos_air` the cosine of the angle on the air side (the incident angle when
// entering, the refracted one when leaving, so that both ways agree).
template <class R>
ISOTRACE_HD inline R schlick(R cos_air, R ior) {
  const R r = (ior - R(1)) / (ior + R(1));
  const R f0 = r * r;
  const R m = R(1) - cos_air;
  const R m2 = m * m;
  return f0 + (R(1) - f0) * (m2 * m2 * m);
}

// The mirror direction of unit dir about the unit normal n.
template <class R>
ISOTRACE_HD inline Vec3<R> reflect_dir(Vec3<R> dir, Vec3<R> n) {
  return dir - (R(2) * dot(dir, n)) * n;
}

// The refracted direction (Snell) of unit dir through the facing unit normal n, with eta the
// ratio of the indices (from / to), cos_i = -dot(dir, n) and cos2_t = 1 - eta^2 (1 - cos_i^2),
// which the caller has found positive (negative: total internal reflection).
template <class R>
ISOTRACE_HD inline Vec3<R> refract_dir(Vec3<R> dir, Vec3<R> n, R eta, R cos_i, R cos2_t) {
  return normalize(eta * dir + (eta * cos_i - core_sqrt(cos2_t)) * n);
}

// A ray of the tree still to trace: where it goes, the weight of its colour, its depth (0: the
// primary ray).
template <class R>
struct PendingRay {
  Ray<R> ray;
  R weight;
  int depth;
};

// The primary ray's result, as render_ray gives it, with the colour of the whole tree: the
// primary hit's t, normal and invalid roots, the evaluations of every ray of the tree. With
// `shade` false only the primary hit is found (t, normal, invalid roots; the colour is black):
// the pixel centre's ray under an even sample grid. One function for both keeps the GPU
// programs to one inlined copy of the march here: a second call of trace_ray for the centre
// made llvmpipe take 21 s instead of 8.5 s to compile glass-blobby with the affine test (the
// plain blobby: 7.7 s).
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline PixelResult<R> render_ray_bounced(const SceneData<R>& sc,
                                                     const ExtraRaysData<R>& xr, const S& s,
                                                     Ray<R> primary, bool shade) {
  PixelResult<R> out;
  Tally tally{};
  out.t = infinity<R>();
  out.invalid = 0u;
  out.normal = Vec3<R>{R(0), R(0), R(0)};
  bool highlight = false;
  Vec3<R> color{R(0), R(0), R(0)};
  const int max_bounces = core_clamp(xr.max_bounces, 0, kBounceStackDepth);
  PendingRay<R> stack[kBounceStackDepth + 1];
  int top = 0;
  stack[top++] = PendingRay<R>{primary, R(1), 0};
  const Vec3<R> zero{R(0), R(0), R(0)};  // a bounced ray leaves a hit, not the eye (camera.h)
  // One ray of the tree per pass: at most 2^(max_bounces + 1) - 1 of them.
  const int rays = (2 << max_bounces) - 1;
  for (int n = 0; n < rays && top > 0; ++n) {
    const PendingRay<R> pr = stack[--top];
    const Hit<R> hit = trace_ray<TEST, REFINE>(sc, s, pr.ray, infinity<R>(), tally);
    if (n == 0) {
      out.t = hit.t;
      out.invalid = hit.invalid;
      highlight = sc.highlight_invalid && hit.first_invalid_t < hit.t;
    }
    if (hit.surface < 0) {
      if (shade) color += pr.weight * sc.background;
      continue;
    }
    const Vec3<R> p = along(pr.ray.origin, pr.ray.dir, hit.t);
    // An implicit surface's normal at its hit in its own frame (render_ray, march_core.h).
    const bool implicit = SceneShape<S>::kind(sc, hit.surface) == kSurfaceImplicit;
    const Vec3<R> normal = surface_normal(sc, s, hit.surface, implicit ? hit.point : p);
    if (n == 0) out.normal = normal;
    if (!shade) break;
    const Vec3<R> nf = face_forward(normal, pr.ray.dir);
    const Vec3<R> local = shade_hit<TEST, REFINE>(sc, s, hit.surface, p, nf, pr.ray.dir, tally);
    const OpticsData<R> op = xr.optics[hit.surface];
    // Entering where the ray runs against the gradient, which points out of f < 0.
    const bool entering = dot(normal, pr.ray.dir) < R(0);
    const R cos_i = -dot(pr.ray.dir, nf);
    const R eta = entering ? R(1) / op.ior : op.ior;
    const R cos2_t = R(1) - eta * eta * (R(1) - cos_i * cos_i);
    const bool total_internal = op.refract > R(0) && !(cos2_t > R(0));
    // Fresnel shares the light between the mirror and the transmission only where the material
    // has both; alone, each weight is the material's own.
    R fresnel = R(1);
    if (op.reflect > R(0) && op.refract > R(0))
      fresnel = total_internal ? R(1) : schlick(entering ? cos_i : core_sqrt(cos2_t), op.ior);
    R w_reflect = op.reflect * fresnel;
    R w_refract = op.reflect > R(0) ? op.refract * (R(1) - fresnel) : op.refract;
    if (total_internal) {
      w_reflect = w_reflect + w_refract;
      w_refract = R(0);
    }
    const R w_local = core_max(R(1) - w_reflect - w_refract, R(0));
    color += (pr.weight * w_local) * local;
    if (pr.depth >= max_bounces) {
      color += (pr.weight * (w_reflect + w_refract)) * sc.background;
      continue;
    }
    // Off the surface by the bias, more for a far hit, whose point is known less exactly.
    const R offset = xr.bias * core_max(R(1), hit.t);
    if (w_refract > R(0))
      stack[top++] = PendingRay<R>{
          Ray<R>{p - offset * nf, refract_dir(pr.ray.dir, nf, eta, cos_i, cos2_t), zero, R(0)},
          pr.weight * w_refract, pr.depth + 1};
    if (w_reflect > R(0))
      stack[top++] = PendingRay<R>{Ray<R>{p + offset * nf, reflect_dir(pr.ray.dir, nf), zero, R(0)},
                                   pr.weight * w_reflect, pr.depth + 1};
  }
  out.evals = tally.evals;
#if ISOTRACE_HOST_TALLY
  out.samples = tally.samples;
#endif
  out.uncertain = tally.uncertain;
  out.splits = tally.splits;
  if (highlight) color = invalid_highlight<R>();
  out.rgba[0] = color.x;
  out.rgba[1] = color.y;
  out.rgba[2] = color.z;
  out.rgba[3] = R(1);
  return out;
}

}  // namespace isotrace::core
