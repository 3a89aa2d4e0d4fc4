// ---- march.glsl: steps 3 to 7 of common/march/march_core.h, function for function: the
// bracket search, refinement with the validity check, the march over one surface's bounds, the
// nearest hit over all surfaces, and the normal. Every constant comes from the plan
// (sc.march, compiled in or read at run time as the program is specialised).

// A right half still to search: its right end (its left end is the right end of the interval
// searched before it) and its depth.
struct Pending {
  Sample hi;
  int depth;
};

// What the bracket search found in one step (march_core.h): nothing, a bracket to refine, or a
// tangent root the leaf search accepted.
const int kFoundNothing = 0;
const int kFoundBracket = 1;
const int kFoundTangent = 2;

struct Found {
  int kind;
  Bracket bracket;
  real t;  // kFoundTangent: the root
};

// A span with f NaN at one end only holds a domain boundary (march_core.h,
// search_domain_edge): bisected towards it, to min(tolerance, width / 16), a sign change
// against the finite end being the bracket.
Found search_domain_edge(int k, Ray ray, Bracket span, inout Tally tally) {
  bool nan_hi = is_nan(span.f_hi);
  real ok = nan_hi ? span.lo : span.hi;
  real bad = nan_hi ? span.hi : span.lo;
  real f_ok = nan_hi ? span.f_lo : span.f_hi;
  real tol = min(sc.march.tolerance, (span.hi - span.lo) / 16.0);
  for (int it = 0; it < sc.march.max_refine && abs(bad - ok) > tol; ++it) {
    real mid = 0.5 * (ok + bad);
    real f_mid = ray_f(k, ray, mid, tally);
    if (is_nan(f_mid)) {
      bad = mid;
    } else if (sign_change(f_ok, f_mid)) {
      Bracket br = nan_hi ? Bracket(ok, mid, f_ok, f_mid) : Bracket(mid, ok, f_mid, f_ok);
      return Found(kFoundBracket, br, mid);
    } else {
      ok = mid;
      f_ok = f_mid;
    }
  }
  return Found(kFoundNothing, span, span.lo);
}

// A leaf a never-missing test kept without a sign change at its ends (march_core.h,
// search_leaf): golden-section search for the least |f|; a sign change met on the way is a
// bracket; a least |f| that fell to validity_shrink of the smaller end |f| while the search
// narrowed to a quarter of the leaf is a tangent root; otherwise the bound was loose.
// A leaf with a NaN at one end only is searched towards the domain boundary it holds.
Found search_leaf(int k, Ray ray, Bracket leaf, inout Tally tally) {
  ++tally.uncertain;
  real width = leaf.hi - leaf.lo;
  if (is_nan(leaf.f_lo) != is_nan(leaf.f_hi)) return search_domain_edge(k, ray, leaf, tally);
  real g = 0.38196601125010515;  // 1 - 1 / golden ratio
  real start = min(abs(leaf.f_lo), abs(leaf.f_hi));
  real lo = leaf.lo;
  real hi = leaf.hi;
  real f_lo = leaf.f_lo;
  real f_hi = leaf.f_hi;
  real x1 = lo + g * (hi - lo);
  real x2 = hi - g * (hi - lo);
  real f1 = ray_f(k, ray, x1, tally);
  real f2 = ray_f(k, ray, x2, tally);
  real tol = min(sc.march.tolerance, width / 16.0);
  for (int it = 0; it < sc.march.max_refine; ++it) {
    if (sign_change(f_lo, f1)) return Found(kFoundBracket, Bracket(lo, x1, f_lo, f1), x1);
    if (sign_change(f1, f2)) return Found(kFoundBracket, Bracket(x1, x2, f1, f2), x1);
    if (sign_change(f2, f_hi)) return Found(kFoundBracket, Bracket(x2, hi, f2, f_hi), x2);
    bool first = abs(f1) < abs(f2);
    real best = first ? f1 : f2;
    bool narrowed = 4.0 * (hi - lo) <= width;
    if (is_nan(best) || is_nan(start)) break;
    if (narrowed && abs(best) > sc.march.validity_shrink * start) break;  // a loose bound
    if (narrowed && hi - lo <= tol) return Found(kFoundTangent, leaf, first ? x1 : x2);
    if (first) {
      hi = x2;
      f_hi = f2;
      x2 = x1;
      f2 = f1;
      x1 = lo + g * (hi - lo);
      f1 = ray_f(k, ray, x1, tally);
    } else {
      lo = x1;
      f_lo = f1;
      x1 = x2;
      f1 = f2;
      x2 = hi - g * (hi - lo);
      f2 = ray_f(k, ray, x2, tally);
    }
  }
  return Found(kFoundNothing, leaf, lo);
}

// Step 4: what [a, b] holds: a bracket, a tangent root (never-missing tests only), or nothing.
// The interval is split depth-first, left half first (nearer the eye, so the first root is
// found first). [lo, hi] is the interval in hand; the stack holds the pending right halves,
// nearest on top, at strictly growing depths: at most kSplitStackDepth of them (the plan's
// max_split; the array has at least one entry).
Found find_bracket(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  Found found = Found(kFoundNothing, Bracket(a.t, b.t, a.f, b.f), a.t);
  // f undefined at one end only: the span beside the boundary is searched.
  if (!kNeverMisses && is_nan(a.f) != is_nan(b.f))
    return search_domain_edge(k, ray, found.bracket, tally);
  // A test that never misses splits a sign change on to the first leaf (march_core.h).
  if (!kNeverMisses && sign_change(a.f, b.f)) {
    found.kind = kFoundBracket;
    return found;
  }
  if (!test_fires(k, ray, a, b, st, tally)) return found;

  Pending stack[kSplitStackDepth > 0 ? kSplitStackDepth : 1];
  int depth_cap = clamp(sc.march.max_split, 0, kSplitStackDepth);
  Sample lo = a;
  Sample hi = b;
  int depth = 0;
  int top = 0;
  // One interval of the binary tree per pass: at most 2^(depth_cap + 1) - 1 of them.
  int intervals = (2 << depth_cap) - 1;
  for (int n = 0; n < intervals; ++n) {
    if (sign_change(lo.f, hi.f) && (!kNeverMisses || depth == depth_cap)) {
      found.kind = kFoundBracket;
      found.bracket = Bracket(lo.t, hi.t, lo.f, hi.f);
      return found;
    }
    // [a, b] itself fired above; below it the test is asked only where its answer counts.
    bool fired = n == 0 || ((depth < depth_cap || kNeverMisses) &&
                            test_fires(k, ray, lo, hi, st, tally));
    if (fired && depth < depth_cap) {
      Sample mid = sample_at(k, ray, 0.5 * (lo.t + hi.t), tally);
      ++tally.splits;
      stack[top++] = Pending(hi, depth + 1);  // [mid, hi], for later
      hi = mid;                               // [lo, mid] now
      ++depth;
      continue;
    }
    if (fired && kNeverMisses) {
      Found in_leaf = search_leaf(k, ray, Bracket(lo.t, hi.t, lo.f, hi.f), tally);
      if (in_leaf.kind != kFoundNothing) return in_leaf;
    }
    if (top == 0) break;
    Pending next = stack[--top];
    lo = hi;
    hi = next.hi;
    depth = next.depth;
  }
  return found;
}

struct RootVerdict {
  real t;
  bool valid;
  real past;  // the far end of the bracket the check read
};

// Steps 5 and 6 (march_core.h, refine_root), in two stages of the refiner under one
// max_refine: to w0 / kValidityNarrowing for the check, which no tolerance enters; then a valid
// root on to the tolerance. The root is valid when max |f| at the first stage's ends fell to at
// most validity_shrink of its start, or, narrowed by kValidityNarrowing once more, to at most
// validity_shrink of that: a pole makes it grow, a jump keeps it, a genuine root makes it fall
// with the bracket width.
RootVerdict refine_root(int k, Ray ray, Bracket br, inout Tally tally) {
  real start = max(abs(br.f_lo), abs(br.f_hi));
  real check_width = (br.hi - br.lo) / real(kValidityNarrowing);
  Refined checked = refine(k, ray, br, check_width, sc.march.max_refine, tally);
  int used = checked.iterations;
  real end_f = max(abs(checked.bracket.f_lo), abs(checked.bracket.f_hi));
  bool finite = !is_nan(checked.bracket.f_lo) && !is_nan(checked.bracket.f_hi) && !is_nan(start);
  bool valid = finite && end_f <= sc.march.validity_shrink * start;
  // The second look where the first failed (march_core.h): narrowed by the same factor again,
  // a root's |f| falls again with the width, a pole's grows and a jump's stays. Only where |f|
  // fell at all; an invalid root's step goes on from the first look's bracket.
  real past = checked.bracket.hi;
  if (finite && !valid && end_f < start && used < sc.march.max_refine) {
    checked = refine(k, ray, checked.bracket, check_width / real(kValidityNarrowing),
                     sc.march.max_refine - used, tally);
    used += checked.iterations;
    real again = max(abs(checked.bracket.f_lo), abs(checked.bracket.f_hi));
    finite = !is_nan(checked.bracket.f_lo) && !is_nan(checked.bracket.f_hi);
    valid = finite && again <= sc.march.validity_shrink * end_f;
  }
  Bracket c = checked.bracket;
  real t = checked.t;
  if (valid && c.hi - c.lo > sc.march.tolerance && used < sc.march.max_refine)
    t = refine(k, ray, c, sc.march.tolerance, sc.march.max_refine - used, tally).t;
  return RootVerdict(t, valid, past);
}

struct SurfaceRoot {
  real t;                // the first valid root, +inf if none
  uint invalid;           // invalid roots met before it
  real first_invalid_t;  // where the first of them was, +inf if none
  real3 point;             // the root in the surface's frame
};

// The ray in the surface's frame from its entry into the bounds (march_core.h, entry_ray;
// docs/design.md "Local frames").
// The given ray's t at the march's s is t_frame + (t_in + s).
struct EntryRay {
  Ray ray;        // origin: the entry point, relative to frame_origin
  real t_frame;  // the given ray's t where the frame places its origin
  real t_in;     // from there to the entry
  real reach;    // the march covers [0, reach] from the entry; below 0 or NaN: a miss
};

EntryRay entry_ray(int k, Ray ray, real t_max) {
  bool from_eye = ray.aim_length > 0.0;
  real3 o = from_eye ? sc.surfaces[k].view_origin + sc.surfaces[k].view_t * ray.lateral
                    : ray.origin - sc.surfaces[k].frame_origin;
  real t_base = from_eye ? sc.surfaces[k].view_t * ray.aim_length : 0.0;
  Span span = clip_to_frame_bounds(k, o, ray.dir, -t_base);
  real t1 = min(span.t1, t_max - t_base);
  Ray local = Ray(along(o, ray.dir, span.t0), ray.dir, real3(0.0), 0.0);
  return EntryRay(local, t_base, span.t0, t1 - span.t0);
}

// Step 3: the first valid root of implicit surface k on the ray, within [0, t_max], marched on
// the entry ray (t from the entry). An invalid root is counted, never shaded, and marching goes
// on through the rest of its step, from the far end of the checked bracket, as a step of its
// own (counted against max_steps).
SurfaceRoot march_surface(int k, Ray given, real t_max, inout Tally tally) {
  SurfaceRoot outr = SurfaceRoot(infinity(), 0u, infinity(), real3(0.0));
  EntryRay entry = entry_ray(k, given, t_max);
  if (!(entry.reach >= 0.0)) return outr;
  Ray ray = entry.ray;
  Span span = Span(0.0, entry.reach);

  Sample a = sample_at(k, ray, span.t0, tally);
  TestState st;
  test_begin(k, ray, a, st, tally);
  bool rest = false;
  Sample rest_end = a;
  for (int i = 0; i < sc.march.max_steps && a.t < span.t1; ++i) {
    Sample b = rest_end;
    if (!rest) {
      real h = test_step(k, ray, a, span.t1, st, tally);
      b = sample_at(k, ray, min(a.t + h, span.t1), tally);
      test_check(k, a, b, st, tally);
    }
    rest = false;
    Found found = find_bracket(k, ray, a, b, st, tally);
    if (found.kind != kFoundNothing) {
      // A tangent root was validated by the leaf search itself; a bracket is refined here.
      RootVerdict root = found.kind == kFoundTangent
                             ? RootVerdict(found.t, true, found.t)
                             : refine_root(k, ray, test_widen(st, found.bracket), tally);
      if (root.valid) {
        outr.t = entry.t_frame + (entry.t_in + root.t);
        outr.point = along(ray.origin, ray.dir, root.t);
        return outr;
      }
      if (outr.invalid == 0u) outr.first_invalid_t = entry.t_frame + (entry.t_in + root.t);
      ++outr.invalid;
      if (root.past > a.t && root.past < b.t) {
        a = sample_at(k, ray, root.past, tally);
        rest_end = b;
        rest = true;
        continue;
      }
    }
    a = b;
  }
  return outr;
}

struct Hit {
  real t;                // +inf: no hit
  int surface;            // -1: no hit
  uint invalid;           // invalid roots met on the way
  real first_invalid_t;  // +inf: none
  real3 point;             // an implicit surface's hit in its frame
};

// Step 2: surfaces in scene order; an implicit surface is marched over [0, best] only, so a
// later surface never searches beyond a nearer hit. The count and each surface's kind are the
// program's constants (kSurfaceCount, surface_kind: march_core.h, SceneShape).
Hit trace_ray(Ray ray, real t_max, inout Tally tally) {
  Hit hit = Hit(t_max, -1, 0u, infinity(), real3(0.0));
  for (int k = 0; k < kSurfaceCount; ++k) {
    int kind = surface_kind(k);
    real t = infinity();
    if (kind == kSurfaceSphere) {
      t = intersect_sphere(ray.origin, ray.dir, sc.surfaces[k].center, sc.surfaces[k].radius, 0.0);
    } else if (kind == kSurfacePlane) {
      t = intersect_plane(ray.origin, ray.dir, sc.surfaces[k].normal, sc.surfaces[k].offset, 0.0);
    } else {
      SurfaceRoot root = march_surface(k, ray, hit.t, tally);
      t = root.t;
      hit.invalid += root.invalid;
      hit.first_invalid_t = min(hit.first_invalid_t, root.first_invalid_t);
      if (t < hit.t) hit.point = root.point;
    }
    if (t < hit.t) {
      hit.t = t;
      hit.surface = k;
    }
  }
  if (hit.surface < 0) hit.t = infinity();
  return hit;
}

// Step 7: the unit normal of surface k at p, as the gradient points (unflipped); p in the
// surface's frame (Hit.point for an implicit surface, scene coordinates for the closed forms).
real3 surface_normal(int k, real3 p) {
  int kind = surface_kind(k);
  if (kind == kSurfaceSphere) return normalize_safe(p - sc.surfaces[k].center);
  if (kind == kSurfacePlane) return sc.surfaces[k].normal;
  return normalize_safe(surface_grad(k, p));
}
