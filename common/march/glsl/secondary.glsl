// ---- secondary.glsl: common/march/secondary.h, function for function, spliced in only for
// scenes with a reflective or refractive material or supersampling: each hit sends a reflected
// and a refracted ray on, up to max_bounces deep, traced with the same test and refiner. The
// tree of rays is walked depth-first with an explicit stack (kBounceStackDepth + 1 rays, the
// plan's max_bounces), never by recursion; its data is the global `rays` (ExtraRaysData).

real schlick(real cos_air, real ior) {
  real r = (ior - 1.0) / (ior + 1.0);
  real f0 = r * r;
  real m = 1.0 - cos_air;
  real m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

real3 reflect_dir(real3 dir, real3 n) { return dir - (2.0 * dot3(dir, n)) * n; }

real3 refract_dir(real3 dir, real3 n, real eta, real cos_i, real cos2_t) {
  return normalize_safe(eta * dir + (eta * cos_i - sqrt(cos2_t)) * n);
}

struct PendingRay {
  Ray ray;
  real weight;
  int depth;
};

// With `shade` false only the primary hit (the pixel centre's ray under an even sample grid).
PixelResult render_ray_bounced(Ray primary, bool shade) {
  PixelResult outp;
  Tally tally = Tally(0u, 0u, 0u);
  outp.t = infinity();
  outp.invalid = 0u;
  outp.normal = real3(0.0);
  bool highlight = false;
  real3 color = real3(0.0);
  int max_bounces = clamp(rays.max_bounces, 0, kBounceStackDepth);
  PendingRay stack[kBounceStackDepth + 1];
  int top = 0;
  stack[top++] = PendingRay(primary, 1.0, 0);
  // One ray of the tree per pass: at most 2^(max_bounces + 1) - 1 of them.
  int ray_count = (2 << max_bounces) - 1;
  for (int n = 0; n < ray_count && top > 0; ++n) {
    PendingRay pr = stack[--top];
    Hit hit = trace_ray(pr.ray, infinity(), tally);
    if (n == 0) {
      outp.t = hit.t;
      outp.invalid = hit.invalid;
      highlight = sc.highlight_invalid != 0 && hit.first_invalid_t < hit.t;
    }
    if (hit.surface < 0) {
      if (shade) color += pr.weight * sc.background;
      continue;
    }
    real3 p = along(pr.ray.origin, pr.ray.dir, hit.t);
    // An implicit surface's normal at its hit in its own frame (shade.glsl, render_pixel).
    bool implicit_hit = surface_kind(hit.surface) == kSurfaceImplicit;
    real3 normal = surface_normal(hit.surface, implicit_hit ? hit.point : p);
    if (n == 0) outp.normal = normal;
    if (!shade) break;
    real3 nf = face_forward(normal, pr.ray.dir);
    real3 local = shade_hit(hit.surface, p, nf, pr.ray.dir, tally);
    OpticsData op = rays.optics[hit.surface];
    // Entering where the ray runs against the gradient, which points out of f < 0.
    bool entering = dot3(normal, pr.ray.dir) < 0.0;
    real cos_i = -dot3(pr.ray.dir, nf);
    real eta = entering ? 1.0 / op.ior : op.ior;
    real cos2_t = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    bool total_internal = op.refract > 0.0 && !(cos2_t > 0.0);
    // Fresnel shares the light between mirror and transmission only where both are set.
    real fresnel = 1.0;
    if (op.reflect > 0.0 && op.refract > 0.0)
      fresnel = total_internal ? 1.0 : schlick(entering ? cos_i : sqrt(cos2_t), op.ior);
    real w_reflect = op.reflect * fresnel;
    real w_refract = op.reflect > 0.0 ? op.refract * (1.0 - fresnel) : op.refract;
    if (total_internal) {
      w_reflect = w_reflect + w_refract;
      w_refract = 0.0;
    }
    real w_local = max(1.0 - w_reflect - w_refract, 0.0);
    color += (pr.weight * w_local) * local;
    if (pr.depth >= max_bounces) {
      color += (pr.weight * (w_reflect + w_refract)) * sc.background;
      continue;
    }
    // Off the surface by the bias, more for a far hit, whose point is known less exactly.
    real offset = rays.bias * max(1.0, hit.t);
    if (w_refract > 0.0)
      stack[top++] = PendingRay(
          Ray(p - offset * nf, refract_dir(pr.ray.dir, nf, eta, cos_i, cos2_t), real3(0.0), 0.0),
          pr.weight * w_refract, pr.depth + 1);
    if (w_reflect > 0.0)
      stack[top++] = PendingRay(Ray(p + offset * nf, reflect_dir(pr.ray.dir, nf), real3(0.0), 0.0),
                                pr.weight * w_reflect, pr.depth + 1);
  }
  outp.evals = tally.evals;
  outp.uncertain = tally.uncertain;
  outp.splits = tally.splits;
  if (highlight) color = invalid_highlight();
  outp.rgba = vec4(vec3(color), 1.0);  // the frame's colour is float in either precision
  return outp;
}
