// ---- march.glsl: steps 3 to 7 of common/march/march_core.h, function for function: the
// bracket search, refinement with the validity check, the march over one surface's bounds, the
// nearest hit over all surfaces, and the normal. Every constant comes from the plan (MARCH_*).

struct Pending {
  Sample a;
  Sample b;
  int depth;
};

// Step 4: a bracket inside [a, b], or false. The interval is split depth-first, left half first
// (nearer the eye, so the first root is found first). The right half is pushed first, so the
// stack never holds more than one pending right half per level: depth + 1 entries.
bool find_bracket(int k, Ray ray, Sample a, Sample b, int max_split, inout uint evals,
                  out Bracket br) {
  br = Bracket(0.0, 0.0, 0.0, 0.0);
  if (sign_change(a.f, b.f)) {
    br = Bracket(a.t, b.t, a.f, b.f);
    return true;
  }
  if (!test_fires(a, b)) return false;

  Pending stack[MAX_SPLIT_DEPTH + 1];
  int depth_cap = clamp(max_split, 0, MAX_SPLIT_DEPTH);
  int top = 0;
  stack[top++] = Pending(a, b, 0);
  while (top > 0) {
    Pending cur = stack[--top];
    if (sign_change(cur.a.f, cur.b.f)) {
      br = Bracket(cur.a.t, cur.b.t, cur.a.f, cur.b.f);
      return true;
    }
    if (cur.depth >= depth_cap || !test_fires(cur.a, cur.b)) continue;
    Sample m = sample_at(k, ray, 0.5 * (cur.a.t + cur.b.t), evals);
    stack[top++] = Pending(m, cur.b, cur.depth + 1);
    stack[top++] = Pending(cur.a, m, cur.depth + 1);
  }
  return false;
}

struct RootVerdict {
  float t;
  bool valid;
};

// Steps 5 and 6. The bracket is narrowed to min(tolerance, w0 / 16), so that one which starts
// narrow still shrinks a few times and the check can see the trend. The root is valid when
// max |f| at the bracket ends fell to at most validity_shrink of its start: a pole makes it
// grow, a jump keeps it, a genuine root makes it fall with the bracket width.
RootVerdict refine_root(int k, Ray ray, Bracket br, inout uint evals) {
  float start = max(abs(br.f_lo), abs(br.f_hi));
  float tol = min(MARCH_TOLERANCE, (br.hi - br.lo) / 16.0);
  Refined r = refine(k, ray, br, tol, MARCH_MAX_REFINE, evals);
  float end_f = max(abs(r.bracket.f_lo), abs(r.bracket.f_hi));
  bool finite = !is_nan(r.bracket.f_lo) && !is_nan(r.bracket.f_hi) && !is_nan(start);
  return RootVerdict(r.t, finite && end_f <= MARCH_VALIDITY_SHRINK * start);
}

struct SurfaceRoot {
  float t;                // the first valid root, +inf if none
  uint invalid;           // invalid roots met before it
  float first_invalid_t;  // where the first of them was, +inf if none
};

// Step 3: the first valid root of implicit surface k on the ray, within [0, t_max]. An invalid
// root is counted, never shaded, and marching goes on from b.
SurfaceRoot march_surface(int k, Ray ray, float t_max, inout uint evals) {
  SurfaceRoot outr = SurfaceRoot(infinity(), 0u, infinity());
  Span span = clip_to_bounds(k, ray.origin, ray.dir);
  span.t1 = min(span.t1, t_max);
  if (span_empty(span)) return outr;

  Sample a = sample_at(k, ray, span.t0, evals);
  for (int i = 0; i < MARCH_MAX_STEPS && a.t < span.t1; ++i) {
    Sample b = sample_at(k, ray, min(a.t + MARCH_STEP, span.t1), evals);
    Bracket br;
    if (find_bracket(k, ray, a, b, MARCH_MAX_SPLIT, evals, br)) {
      RootVerdict root = refine_root(k, ray, br, evals);
      if (root.valid) {
        outr.t = root.t;
        return outr;
      }
      if (outr.invalid == 0u) outr.first_invalid_t = root.t;
      ++outr.invalid;
    }
    a = b;
  }
  return outr;
}

struct Hit {
  float t;                // +inf: no hit
  int surface;            // -1: no hit
  uint invalid;           // invalid roots met on the way
  float first_invalid_t;  // +inf: none
};

// Step 2: surfaces in scene order; an implicit surface is marched over [0, best] only, so a
// later surface never searches beyond a nearer hit.
Hit trace_ray(Ray ray, float t_max, inout uint evals) {
  Hit hit = Hit(t_max, -1, 0u, infinity());
  for (int k = 0; k < SURFACE_COUNT; ++k) {
    float t = infinity();
    if (SURFACES[k].kind == SURFACE_SPHERE) {
      t = intersect_sphere(ray.origin, ray.dir, SURFACES[k].center, SURFACES[k].radius, 0.0);
    } else if (SURFACES[k].kind == SURFACE_PLANE) {
      t = intersect_plane(ray.origin, ray.dir, SURFACES[k].normal, SURFACES[k].offset, 0.0);
    } else {
      SurfaceRoot root = march_surface(k, ray, hit.t, evals);
      t = root.t;
      hit.invalid += root.invalid;
      hit.first_invalid_t = min(hit.first_invalid_t, root.first_invalid_t);
    }
    if (t < hit.t) {
      hit.t = t;
      hit.surface = k;
    }
  }
  if (hit.surface < 0) hit.t = infinity();
  return hit;
}

// Step 7: the unit normal of surface k at p, as the gradient points (unflipped).
vec3 surface_normal(int k, vec3 p) {
  if (SURFACES[k].kind == SURFACE_SPHERE) return normalize_safe(p - SURFACES[k].center);
  if (SURFACES[k].kind == SURFACE_PLANE) return SURFACES[k].normal;
  return normalize_safe(surface_grad(k, p));
}
