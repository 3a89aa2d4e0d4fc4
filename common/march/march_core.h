// THE marching algorithm (docs/design.md "Marching"), written once. The host compiler builds it
// for the cpu path (common/cpu/), NVRTC receives this file and the headers it includes as
// strings for the CUDA kernel, and the GLSL twin (common/march/glsl/) mirrors it line for line. It
// includes nothing but its own small headers (listed in common/march/core_files.h): no standard
// library, no GLM, no exceptions, no recursion, no allocation, and every loop has a bound from the
// plan.
//
// Template parameters, all compile-time:
//   TEST    an IntervalTest (methods.h): IntervalTestRule<TEST> in interval_tests.h
//   REFINE  a Refiner (methods.h): RefinerRule<REFINE> in refiners.h
//   R       the scalar: float for the rendering paths, double in tests
//   S       the surfaces: a type with const member functions
//             R       f(int k, Vec3<R> p)                             f of surface k
//             R       f_dfdt(int k, Vec3<R> p, Vec3<R> d, R& df_dt)   f, and df/dt = grad f . d
//             Vec3<R> grad(int k, Vec3<R> p)                          grad f (normals)
//             Range<R> f_range(int k, Vec3<R> o, Vec3<R> d, R t0, R t1)  f over o + [t0, t1] d
//             Affine<R> f_affine(...), Range<R> f_slope_range(...)      likewise, affine; df/dt
//             void ray_poly(int k, Vec3<R> o, Vec3<R> d, RayPoly<R>& p)  f(o + t d) in powers of t
//           each called only when IntervalTestRule<TEST> says it reads it (kUsesDerivative,
//           kUsesRange, ...), so a kernel need not define what its test does not read.
//
// The algorithm, per pixel:
//  1. Ray. primary_ray (camera.h): docs/design.md "Camera and pixels"; dir is unit, t is distance.
//  2. Nearest hit (trace_ray). Surfaces are visited in scene order with best = +inf. Spheres and
//     planes are solved in closed form (geometry.h); an implicit surface is marched over its
//     bounds clipped to [0, best], so a later surface never searches beyond a nearer hit.
//  3. March (march_surface). The ray is taken into the surface's frame and its origin moved to
//     its entry into the bounds (entry_ray; docs/design.md "Local frames"): the march's t and
//     coordinates stay small, and the root's t is the entry's plus the march's. The bounds
//     (sphere or box) give [t0, t1], t0 >= 0. Intervals
//     [a, b], b = min(a + h, t1), at most max_steps of them, h the test's step: the plan's
//     fixed step for most tests, a Lipschitz distance for `lipschitz`, an adapted one for `amp`.
//     f (or f and df/dt, for the tests that read the slope) is evaluated once per interval
//     end, each evaluation counted.
//  4. Bracket (find_bracket). A sign change of f across [a, b] is the bracket (for a test that
//     never misses, only at the split depth: it splits on towards the first root). Otherwise, if
//     the interval test fires, [a, b] is split depth-first, left half first (nearer the eye, so the
//     first root is found first), applying the same test to the halves, down to max_split levels
//     (an explicit stack of at most max_split pending right halves). The first sub-interval with
//     a sign change is the bracket; none means no root in [a, b]. For a test that never misses
//     (`interval`), a leaf at the depth limit that still fires is searched as it is
//     (search_leaf): a sign change inside it is a bracket, a tangent root there is found and
//     validated, a loose bound is left for the next interval, and the leaf is counted.
//     For the other tests a step with f NaN at one end only is searched towards the domain
//     boundary it holds (search_domain_edge): its ends' signs say nothing.
//  5. Refine (refine_root). The refiner narrows the bracket in two stages under one cap of
//     max_refine iterations: to w0 / kValidityNarrowing (w0 its start width) for the validity
//     check, then a valid root on to the tolerance.
//  6. Validity. Let F = max(|f(lo)|, |f(hi)|) over the bracket ends. The root is invalid when
//     f is NaN at an end, or F at the end of the first stage > validity_shrink * F at its
//     start and a second look (where F fell at all), the bracket narrowed by
//     kValidityNarrowing again, does not see F fall to validity_shrink of that: a pole makes
//     |f| grow as the bracket closes on it, a jump keeps it constant, a genuine root makes it
//     fall with the bracket width. (|f| / |grad f| alone would be fooled by a pole.) No tolerance
//     enters the first stage, so neither does the verdict. An invalid root is counted, never
//     shaded, and marching goes on through the rest of its step, from the far end of the checked
//     bracket. The first valid root of a surface ends its march.
//  7. Normal. Closed form for spheres and planes, else normalize(grad f) at the hit; stored as
//     it is (unflipped), turned towards the eye only for shading.
//  8. Shade (shade_hit). ambient * colour, plus per light Lambert + Blinn-Phong (shade.h). When
//     SceneData::shadows is set, a shadow ray from the hit (offset by shadow_bias along the
//     facing normal) is traced to each light first, with the same test and refiner; any hit
//     before the light puts the point in shadow. Nothing of this runs when shadows is off.
//     No hit: the background colour. With highlight_invalid, a ray that met an invalid root
//     before its first valid hit (or had no hit) is painted magenta (1, 0, 1).
//  9. Output (PixelResult): rgba (alpha is always 1), t (+inf: no hit), the normal (0 if none),
//     and the tally: evaluations of f, f_dfdt and f_range spent on the pixel (shadow rays
//     included), invalid roots met, uncertain leaves kept, bracket splits.
//
// Entry points for a kernel:
//   PixelResult<R> render_pixel<TEST, REFINE>(const SceneData<R>&, const S&, int i, int j)
//   PixelResult<R> render_ray<TEST, REFINE>(const SceneData<R>&, const S&, Ray<R>)
//   Hit<R>         trace_ray<TEST, REFINE>(const SceneData<R>&, const S&, Ray<R>, R t_max,
//                                          Tally& tally)
#pragma once

#include "common/march/camera.h"
#include "common/march/geometry.h"
#include "common/march/interval_tests.h"
#include "common/march/refiners.h"
#include "common/march/scene_data.h"
#include "common/march/shade.h"

namespace isotrace::core {

// f along the ray as a function of t, for the refiners; counts every evaluation.
template <class R, class S>
struct RayFunction {
  const S* surfaces;
  int k;
  Ray<R> ray;
  Tally* tally;
  ISOTRACE_HD R operator()(R t) const {
    count_evaluations(*tally, 1u);
    return surfaces->f(k, along(ray.origin, ray.dir, t));
  }
  // f and df/dt at t, for a refiner that reads the slope (newton): two evaluations in the
  // tally, f's and its derivative's (refiners.h, RefinerRule<Refiner::newton>, says why).
  ISOTRACE_HD R with_slope(R t, R& df_dt) const {
    count_evaluations(*tally, 2u);
    return surfaces->f_dfdt(k, along(ray.origin, ray.dir, t), ray.dir, df_dt);
  }
};

// One sample at t: f alone, or f and df/dt when the interval test reads the derivative.
template <IntervalTest TEST, class R, class S>
ISOTRACE_HD inline Sample<R> sample_at(const S& s, int k, Ray<R> ray, R t, Tally& tally) {
  count_sample(tally);
  const Vec3<R> p = along(ray.origin, ray.dir, t);
  if constexpr (IntervalTestRule<TEST>::kUsesDerivative) {
    R df = R(0);
    const R f = s.f_dfdt(k, p, ray.dir, df);
    return Sample<R>{t, f, df};
  } else {
    return Sample<R>{t, s.f(k, p), R(0)};
  }
}

// Whether shadow rays are compiled in: always on the host, where SceneData::shadows decides;
// a kernel compiled for one plan leaves them out when the plan traces none (the GLSL twin
// splices shadow_test.glsl in on the same condition).
#ifdef ISOTRACE_SHADOW_RAYS
constexpr bool kShadowRays = ISOTRACE_SHADOW_RAYS != 0;
#else
constexpr bool kShadowRays = true;
#endif

// The split stack's capacity: the core's bound, unless the includer compiles for one plan.
#ifdef ISOTRACE_SPLIT_STACK_DEPTH
constexpr int kSplitStackDepth = ISOTRACE_SPLIT_STACK_DEPTH;
static_assert(kSplitStackDepth >= 0 && kSplitStackDepth <= kMaxSplitDepth,
              "ISOTRACE_SPLIT_STACK_DEPTH must lie in [0, kMaxSplitDepth]");
#else
constexpr int kSplitStackDepth = kMaxSplitDepth;
#endif

// The scene's structure: how many surfaces and lights, and each surface's kind. A kernel
// compiled for one plan states it at compile time through S (the printed program's
// SceneSurfaces, docs/design.md "Kernel specialisation"):
//   static constexpr int kSurfaceCount, kLightCount;
//   static constexpr int kind(int k);   // SurfaceKind of surface k
// Then the loops over surfaces and lights have compile-time bounds and each surface's kind is
// a constant: a scene of one implicit surface keeps no loop over surfaces, no closed-form
// branch and no kind test, and the marcher holds no state for the others. An S without them
// (the cpu path's) reads SceneData's counts and kinds at run time: the same code, the same
// visits in the same order, so the same results and evaluation counts.
template <class...>
using VoidT = void;

template <class S, class = void>
struct SceneShape {
  template <class R>
  ISOTRACE_HD static int surface_count(const SceneData<R>& sc) {
    return sc.surface_count;
  }
  template <class R>
  ISOTRACE_HD static int light_count(const SceneData<R>& sc) {
    return sc.light_count;
  }
  template <class R>
  ISOTRACE_HD static int kind(const SceneData<R>& sc, int k) {
    return sc.surfaces[k].kind;
  }
};

template <class S>
struct SceneShape<S, VoidT<decltype(S::kSurfaceCount), decltype(S::kLightCount)>> {
  template <class R>
  ISOTRACE_HD static constexpr int surface_count(const SceneData<R>&) {
    return S::kSurfaceCount;
  }
  template <class R>
  ISOTRACE_HD static constexpr int light_count(const SceneData<R>&) {
    return S::kLightCount;
  }
  template <class R>
  ISOTRACE_HD static constexpr int kind(const SceneData<R>&, int k) {
    return S::kind(k);
  }
};

// What the bracket search found in one step: nothing, a bracket (a sign change, to refine), or
// a tangent root that the leaf search accepted (already refined).
enum FoundKind : int { kFoundNothing = 0, kFoundBracket = 1, kFoundTangent = 2 };

template <class R>
struct Found {
  int kind;  // FoundKind
  Bracket<R> bracket;
  R t;  // kFoundTangent: the root
};

// A span with f undefined (NaN) at one end only holds a domain boundary, and a root may lie
// between the finite end and it (scenes/hard/nan-domain.toml: f < 0 in a thin layer between
// the surface and the boundary). A NaN is "not negative", so the span's ends show no sign change
// where f > 0 at the finite end, and one towards a NaN where f < 0 there: neither says anything.
// The span is bisected towards the boundary instead, to min(tolerance, width / 16) under
// max_refine evaluations: a NaN midpoint moves the boundary end, a finite one without a sign
// change the finite end, and a sign change against the finite end is the bracket. Nothing
// found: no root is left beside the boundary that a sample this fine can see.
template <class R, class Fn>
ISOTRACE_HD inline Found<R> search_domain_edge(const Fn& fn, Bracket<R> span,
                                               const MarchData<R>& m) {
  const bool nan_hi = is_nan(span.f_hi);
  R ok = nan_hi ? span.lo : span.hi, bad = nan_hi ? span.hi : span.lo;
  R f_ok = nan_hi ? span.f_lo : span.f_hi;
  const R tol = core_min(m.tolerance, (span.hi - span.lo) / R(16));
  for (int it = 0; it < m.max_refine && core_abs(bad - ok) > tol; ++it) {
    const R mid = R(0.5) * (ok + bad);
    const R f_mid = fn(mid);
    if (is_nan(f_mid)) {
      bad = mid;
    } else if (sign_change(f_ok, f_mid)) {
      const Bracket<R> br =
          nan_hi ? Bracket<R>{ok, mid, f_ok, f_mid} : Bracket<R>{mid, ok, f_mid, f_ok};
      return Found<R>{kFoundBracket, br, mid};
    } else {
      ok = mid;
      f_ok = f_mid;
    }
  }
  return Found<R>{kFoundNothing, span, span.lo};
}

// A leaf of the split tree that a never-missing test kept without a sign change at its ends:
// a root touches the ray there (a tangent contact), two roots lie closer than the leaf, or
// nothing does and the test's bound was loose. Golden-section search for the least |f| in the
// leaf, under max_refine iterations:
//   - a sign change met on the way is an ordinary bracket, refined as any other;
//   - the least |f| is a tangent root once it has fallen to validity_shrink of the smaller |f|
//     at the leaf's ends while the search narrowed to a quarter of the leaf or less: a double
//     root's |f| falls with the square of the distance, so a quarter of the width is a
//     sixteenth of |f|;
//   - a search that has narrowed to a quarter of the leaf with |f| still above that bound
//     stops: a loose bound, not a root, and the bracket search goes on to the next interval.
// A leaf with f undefined (NaN) at one end only holds a domain boundary; the extension, taken
// over the part of the leaf where f is defined, still held 0: search_domain_edge.
// Every leaf searched is counted as uncertain.
template <class R, class Fn>
ISOTRACE_HD inline Found<R> search_leaf(const Fn& fn, Bracket<R> leaf, const MarchData<R>& m,
                                        Tally& tally) {
  ++tally.uncertain;
  const R width = leaf.hi - leaf.lo;
  if (is_nan(leaf.f_lo) != is_nan(leaf.f_hi)) return search_domain_edge(fn, leaf, m);
  const R g = R(0.38196601125010515);  // 1 - 1 / golden ratio
  const R start = core_min(core_abs(leaf.f_lo), core_abs(leaf.f_hi));
  R lo = leaf.lo, hi = leaf.hi, f_lo = leaf.f_lo, f_hi = leaf.f_hi;
  R x1 = lo + g * (hi - lo), x2 = hi - g * (hi - lo);
  R f1 = fn(x1), f2 = fn(x2);
  const R tol = core_min(m.tolerance, width / R(16));
  for (int it = 0; it < m.max_refine; ++it) {
    // lo < x1 < x2 < hi: a sign change between two neighbours is a bracket.
    if (sign_change(f_lo, f1)) return Found<R>{kFoundBracket, Bracket<R>{lo, x1, f_lo, f1}, x1};
    if (sign_change(f1, f2)) return Found<R>{kFoundBracket, Bracket<R>{x1, x2, f1, f2}, x1};
    if (sign_change(f2, f_hi)) return Found<R>{kFoundBracket, Bracket<R>{x2, hi, f2, f_hi}, x2};
    const bool first = core_abs(f1) < core_abs(f2);
    const R best = first ? f1 : f2;
    const bool narrowed = R(4) * (hi - lo) <= width;
    if (is_nan(best) || is_nan(start)) break;
    if (narrowed && core_abs(best) > m.validity_shrink * start) break;  // no root: a loose bound
    if (narrowed && hi - lo <= tol) return Found<R>{kFoundTangent, leaf, first ? x1 : x2};
    if (first) {
      hi = x2;
      f_hi = f2;
      x2 = x1;
      f2 = f1;
      x1 = lo + g * (hi - lo);
      f1 = fn(x1);
    } else {
      lo = x1;
      f_lo = f1;
      x1 = x2;
      f1 = f2;
      x2 = hi - g * (hi - lo);
      f2 = fn(x2);
    }
  }
  return Found<R>{kFoundNothing, leaf, lo};
}

// Step 4: what [a, b] holds: a bracket (a sign change), a tangent root (never-missing tests
// only, from a leaf the split depth stopped at; see search_leaf), or nothing.
template <IntervalTest TEST, class R, class S, class Fn, class State>
ISOTRACE_HD inline Found<R> find_bracket(const S& s, const Fn& fn, const MarchData<R>& m, int k,
                                         Ray<R> ray, Sample<R> a, Sample<R> b, State& st,
                                         Tally& tally) {
  using Test = IntervalTestRule<TEST>;
  Found<R> found{kFoundNothing, Bracket<R>{a.t, b.t, a.f, b.f}, a.t};
  // f undefined at one end only: the ends' signs say nothing, the span beside the boundary is
  // searched (search_domain_edge). A never-missing test's extension sees into the step itself.
  if (!Test::kNeverMisses && is_nan(a.f) != is_nan(b.f))
    return search_domain_edge(fn, found.bracket, m);
  // A sign change across [a, b] is the bracket, except for a test that never misses: [a, b]
  // may hold three roots, of which the refiner would find any. Such a test splits on, left
  // half first, and its bracket is the first leaf at the split depth that changes sign (or
  // the first leaf it searches): the first root, to a leaf's width.
  if (!Test::kNeverMisses && sign_change(a.f, b.f)) {
    found.kind = kFoundBracket;
    return found;
  }
  if (!Test::fires(s, k, ray, a, b, st, tally)) return found;

  // Depth-first, left half first: [lo, hi] is the interval in hand, and the stack holds the
  // right halves still pending, nearest on top. Together they tile [lo, b] in order, so an
  // entry needs only its right end: its left end is the right end of the interval before it.
  // Depths grow strictly up the stack, within [1, depth_cap]: depth_cap entries at most. A
  // kernel compiled for one plan sizes the stack for that plan's depth
  // (ISOTRACE_SPLIT_STACK_DEPTH, above): on a GPU it lives in local memory, and its size alone
  // has been seen to double a frame's time there, even on rays that never split.
  struct Pending {
    Sample<R> hi;
    int depth;
  };
  Pending stack[kSplitStackDepth > 0 ? kSplitStackDepth : 1];
  const int depth_cap = core_clamp(m.max_split, 0, kSplitStackDepth);
  Sample<R> lo = a, hi = b;
  int depth = 0, top = 0;
  // One interval of the binary tree per pass: at most 2^(depth_cap + 1) - 1 of them.
  const int intervals = (2 << depth_cap) - 1;
  for (int n = 0; n < intervals; ++n) {
    if (sign_change(lo.f, hi.f) && (!Test::kNeverMisses || depth == depth_cap)) {
      found.kind = kFoundBracket;
      found.bracket = Bracket<R>{lo.t, hi.t, lo.f, hi.f};
      return found;
    }
    // [a, b] itself fired above. Below it a test is asked again only where its answer counts:
    // to split, or, for a test that never misses, to search a leaf at the split depth.
    const bool fired = n == 0 || ((depth < depth_cap || Test::kNeverMisses) &&
                                  Test::fires(s, k, ray, lo, hi, st, tally));
    if (fired && depth < depth_cap) {
      const Sample<R> mid = sample_at<TEST>(s, k, ray, R(0.5) * (lo.t + hi.t), tally);
      ++tally.splits;
      stack[top++] = Pending{hi, depth + 1};  // [mid, hi], for later
      hi = mid;                               // [lo, mid] now
      ++depth;
      continue;
    }
    if (fired && Test::kNeverMisses) {
      const Found<R> in_leaf = search_leaf(fn, Bracket<R>{lo.t, hi.t, lo.f, hi.f}, m, tally);
      if (in_leaf.kind != kFoundNothing) return in_leaf;
    }
    if (top == 0) break;
    const Pending next = stack[--top];
    lo = hi;
    hi = next.hi;
    depth = next.depth;
  }
  return found;
}

template <class R>
struct RootVerdict {
  R t;
  bool valid;
  R past;  // the far end of the bracket the check read: an invalid root's step goes on from here
};

// Steps 5 and 6: refine the bracket, then decide whether f really vanishes there, in two stages
// of the same refiner under one max_refine between them:
//   1. for the check: to w0 / kValidityNarrowing, w0 the start width. No tolerance enters
//      this stage, and the verdict reads its bracket alone: invalid when f is NaN at an end, or
//      F = max |f| at its ends exceeds validity_shrink times F at the start and, narrowed
//      once more by kValidityNarrowing, F does not fall to validity_shrink of that again;
//   2. for the answer: a valid root's bracket on to the tolerance, where stage 1 left it
//      wider. An invalid root costs no second stage.
template <Refiner REFINE, class R, class Fn>
ISOTRACE_HD inline RootVerdict<R> refine_root(const Fn& fn, Bracket<R> br, const MarchData<R>& m) {
  using Rule = RefinerRule<REFINE>;
  const R start = core_max(core_abs(br.f_lo), core_abs(br.f_hi));
  const R check_width = (br.hi - br.lo) / R(kValidityNarrowing);
  Refined<R> checked = Rule::refine(fn, br, check_width, m.max_refine);
  int used = checked.iterations;
  R end = core_max(core_abs(checked.bracket.f_lo), core_abs(checked.bracket.f_hi));
  bool finite = !is_nan(checked.bracket.f_lo) && !is_nan(checked.bracket.f_hi) && !is_nan(start);
  bool valid = finite && end <= m.validity_shrink * start;
  // A second look where the first failed: a step that holds several roots of a steep f (hard/
  // high-frequency) starts from ends whose |f| says little of f's slope, and a genuine root's
  // bracket at w0 / 256 can still keep |f| above validity_shrink of them. Narrowed by the same
  // factor again, a root's |f| falls again with the width, a pole's grows and a jump's stays.
  // Only where |f| fell at all (a pole's grew: it pays nothing more); an invalid root's step
  // goes on from the first look's bracket, as it did without the second.
  const R past = checked.bracket.hi;
  if (finite && !valid && end < start && used < m.max_refine) {
    checked =
        Rule::refine(fn, checked.bracket, check_width / R(kValidityNarrowing), m.max_refine - used);
    used += checked.iterations;
    const R again = core_max(core_abs(checked.bracket.f_lo), core_abs(checked.bracket.f_hi));
    finite = !is_nan(checked.bracket.f_lo) && !is_nan(checked.bracket.f_hi);
    valid = finite && again <= m.validity_shrink * end;
  }
  const Bracket<R> c = checked.bracket;
  R t = checked.t;
  if (valid && c.hi - c.lo > m.tolerance && used < m.max_refine)
    t = Rule::refine(fn, c, m.tolerance, m.max_refine - used).t;
  return RootVerdict<R>{t, valid, past};
}

// What marching one implicit surface found.
template <class R>
struct SurfaceRoot {
  R t;                // the first valid root, +inf if none
  unsigned invalid;   // invalid roots met before it
  R first_invalid_t;  // where the first of them was, +inf if none
  Vec3<R> point;      // the root in the surface's frame (its normal is taken there)
};

// The ray as the march of one surface sees it (docs/design.md "Local frames"): in the
// surface's frame, with its origin moved to where it enters the bounds, so that the march's t
// and coordinates stay as small as the bounds whatever the distances. A primary ray is placed
// by the host's view of the surface (SurfaceData::view_origin, computed in double), any other
// (a shadow ray) by its own origin.
// The given ray's t at the march's t = s is t_frame + (t_in + s): t_frame, large for a far
// camera, is added once, to a sum that is as small as the bounds.
template <class R>
struct EntryRay {
  Ray<R> ray;  // origin: the entry point, relative to frame_origin
  R t_frame;   // the given ray's t where the frame places its origin (view_t * aim_length)
  R t_in;      // from there to the entry
  R reach;     // the march covers [0, reach] from the entry; below 0 or NaN: it misses
};

template <class R>
ISOTRACE_HD inline EntryRay<R> entry_ray(const SurfaceData<R>& surf, Ray<R> ray, R t_max) {
  const bool from_eye = ray.aim_length > R(0);
  const Vec3<R> o =
      from_eye ? surf.view_origin + surf.view_t * ray.lateral : ray.origin - surf.frame_origin;
  const R t_base = from_eye ? surf.view_t * ray.aim_length : R(0);
  const Span<R> span = clip_to_frame_bounds(surf, o, ray.dir, -t_base);
  const R t1 = core_min(span.t1, t_max - t_base);
  const Ray<R> local{along(o, ray.dir, span.t0), ray.dir, Vec3<R>{R(0), R(0), R(0)}, R(0)};
  return EntryRay<R>{local, t_base, span.t0, t1 - span.t0};
}

// Step 3: the first valid root of implicit surface k on the ray, within [0, t_max]. The march
// runs on the entry ray (entry_ray): its t below is measured from the entry.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline SurfaceRoot<R> march_surface(const SceneData<R>& sc, const S& s, int k,
                                                Ray<R> given, R t_max, Tally& tally) {
  SurfaceRoot<R> out{infinity<R>(), 0u, infinity<R>(), Vec3<R>{R(0), R(0), R(0)}};
  const EntryRay<R> entry = entry_ray(sc.surfaces[k], given, t_max);
  if (!(entry.reach >= R(0))) return out;
  const Ray<R> ray = entry.ray;
  const Span<R> span{R(0), entry.reach};

  const MarchData<R>& m = sc.march;
  using Test = IntervalTestRule<TEST>;
  const RayFunction<R, S> fn{&s, k, ray, &tally};
  Sample<R> a = sample_at<TEST>(s, k, ray, span.t0, tally);
  typename Test::template State<R> st;
  Test::begin(sc, s, k, ray, a, st, tally);
  // After an invalid root the rest of its step, from just past the bracket the check read to
  // the step's end, is searched as a step of its own (a root behind a pole in the same step:
  // scenes/hard/pole-near-root.toml); it counts against max_steps like any other.
  bool rest = false;
  Sample<R> rest_end = a;
  for (int i = 0; i < m.max_steps && a.t < span.t1; ++i) {
    Sample<R> b = rest_end;
    if (!rest) {
      const R h = Test::step(sc, s, k, ray, a, span.t1, st, tally);
      b = sample_at<TEST>(s, k, ray, core_min(a.t + h, span.t1), tally);
      Test::check(sc, k, a, b, st, tally);
    }
    rest = false;
    const Found<R> found = find_bracket<TEST>(s, fn, m, k, ray, a, b, st, tally);
    if (found.kind != kFoundNothing) {
      // A tangent root was validated by the leaf search itself; a bracket is refined here.
      const RootVerdict<R> root = found.kind == kFoundTangent
                                      ? RootVerdict<R>{found.t, true, found.t}
                                      : refine_root<REFINE>(fn, Test::widen(st, found.bracket), m);
      if (root.valid) {
        out.t = entry.t_frame + (entry.t_in + root.t);
        out.point = along(ray.origin, ray.dir, root.t);
        return out;
      }
      if (out.invalid == 0u) out.first_invalid_t = entry.t_frame + (entry.t_in + root.t);
      ++out.invalid;
      if (root.past > a.t && root.past < b.t) {
        a = sample_at<TEST>(s, k, ray, root.past, tally);
        rest_end = b;
        rest = true;
        continue;
      }
    }
    a = b;
  }
  return out;
}

// The nearest hit of a ray over all surfaces.
template <class R>
struct Hit {
  R t;                // +inf: no hit
  int surface;        // -1: no hit
  unsigned invalid;   // invalid roots met on the way (see march_surface)
  R first_invalid_t;  // +inf: none
  Vec3<R> point;      // an implicit surface's hit in its frame (SurfaceRoot::point)
};

// Step 2.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline Hit<R> trace_ray(const SceneData<R>& sc, const S& s, Ray<R> ray, R t_max,
                                    Tally& tally) {
  using Shape = SceneShape<S>;
  Hit<R> hit{t_max, -1, 0u, infinity<R>(), Vec3<R>{R(0), R(0), R(0)}};
  // A compile-time count is unrolled, so that each surface's kind and index are constants.
  ISOTRACE_UNROLL
  for (int k = 0; k < Shape::surface_count(sc); ++k) {
    const SurfaceData<R>& surf = sc.surfaces[k];
    const int kind = Shape::kind(sc, k);
    R t = infinity<R>();
    if (kind == kSurfaceSphere) {
      t = intersect_sphere(ray.origin, ray.dir, surf.center, surf.radius, R(0));
    } else if (kind == kSurfacePlane) {
      t = intersect_plane(ray.origin, ray.dir, surf.normal, surf.offset, R(0));
    } else {
      const SurfaceRoot<R> root = march_surface<TEST, REFINE>(sc, s, k, ray, hit.t, tally);
      t = root.t;
      hit.invalid += root.invalid;
      hit.first_invalid_t = core_min(hit.first_invalid_t, root.first_invalid_t);
      if (t < hit.t) hit.point = root.point;
    }
    if (t < hit.t) {
      hit.t = t;
      hit.surface = k;
    }
  }
  if (hit.surface < 0) hit.t = infinity<R>();
  return hit;
}

// Step 7: the unit normal of surface k at p, as the gradient points (unflipped). p is in the
// surface's frame: Hit::point for an implicit surface, scene coordinates for the closed forms.
template <class R, class S>
ISOTRACE_HD inline Vec3<R> surface_normal(const SceneData<R>& sc, const S& s, int k, Vec3<R> p) {
  const SurfaceData<R>& surf = sc.surfaces[k];
  const int kind = SceneShape<S>::kind(sc, k);
  if (kind == kSurfaceSphere) return normalize(p - surf.center);
  if (kind == kSurfacePlane) return surf.normal;
  return normalize(s.grad(k, p));
}

// Step 8: the colour of a hit at p on surface k, seen along dir, with facing normal n.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline Vec3<R> shade_hit(const SceneData<R>& sc, const S& s, int k, Vec3<R> p,
                                     Vec3<R> n, Vec3<R> dir, Tally& tally) {
  const MaterialData<R>& mat = sc.surfaces[k].material;
  Vec3<R> color = sc.ambient * mat.color;
  const Vec3<R> v = -dir;
  for (int li = 0; li < SceneShape<S>::light_count(sc); ++li) {
    const LightData<R>& light = sc.lights[li];
    const Vec3<R> to_light = light.position - p;
    const R dist = length(to_light);
    if (!(dist > R(0))) continue;
    const Vec3<R> l = to_light * (R(1) / dist);
    if (!(dot(n, l) > R(0))) continue;  // behind the surface: no light, and no shadow ray
    if (kShadowRays && sc.shadows) {
      const Vec3<R> o = p + sc.march.shadow_bias * n;
      const Vec3<R> to = light.position - o;
      const R reach = length(to);
      const Ray<R> shadow{o, to * (R(1) / reach), Vec3<R>{R(0), R(0), R(0)}, R(0)};
      if (trace_ray<TEST, REFINE>(sc, s, shadow, reach, tally).surface >= 0) continue;
    }
    color += blinn_phong(mat, light.color, n, l, v);
  }
  return color;
}

template <class R>
struct PixelResult {
  R rgba[4];
  R t;             // +inf: no hit
  Vec3<R> normal;  // unit, unflipped; 0 where no hit
  unsigned evals;  // evaluations of f, f_dfdt or f_range, shadow rays included
#if ISOTRACE_HOST_TALLY
  unsigned samples;  // of evals, the march's samples (Tally::samples)
#endif
  unsigned invalid;    // invalid roots met
  unsigned uncertain;  // leaves kept on the suspicion of a tangent root (never-missing tests)
  unsigned splits;     // bracket-search splits
};

// Steps 2 to 9 for one ray.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline PixelResult<R> render_ray(const SceneData<R>& sc, const S& s, Ray<R> ray) {
  PixelResult<R> out;
  Tally tally{};
  const Hit<R> hit = trace_ray<TEST, REFINE>(sc, s, ray, infinity<R>(), tally);
  out.t = hit.t;
  out.invalid = hit.invalid;
  Vec3<R> color = sc.background;
  out.normal = Vec3<R>{R(0), R(0), R(0)};
  if (hit.surface >= 0) {
    const Vec3<R> p = along(ray.origin, ray.dir, hit.t);
    const bool implicit = SceneShape<S>::kind(sc, hit.surface) == kSurfaceImplicit;
    out.normal = surface_normal(sc, s, hit.surface, implicit ? hit.point : p);
    const Vec3<R> n = face_forward(out.normal, ray.dir);
    color = shade_hit<TEST, REFINE>(sc, s, hit.surface, p, n, ray.dir, tally);
  }
  out.evals = tally.evals;
#if ISOTRACE_HOST_TALLY
  out.samples = tally.samples;
#endif
  out.uncertain = tally.uncertain;
  out.splits = tally.splits;
  if (sc.highlight_invalid && hit.first_invalid_t < hit.t) color = invalid_highlight<R>();
  out.rgba[0] = color.x;
  out.rgba[1] = color.y;
  out.rgba[2] = color.z;
  out.rgba[3] = R(1);
  return out;
}

// The whole pipeline for pixel (i, j): what a kernel thread calls.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline PixelResult<R> render_pixel(const SceneData<R>& sc, const S& s, int i, int j) {
  return render_ray<TEST, REFINE>(sc, s, primary_ray(sc.camera, sc.width, sc.height, i, j));
}

}  // namespace isotrace::core
