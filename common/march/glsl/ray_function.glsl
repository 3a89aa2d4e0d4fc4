// ---- ray_function.glsl: f along the ray as a function of t, for the refiners and the leaf
// search; counts each evaluation (count_evaluations; march_core.h, RayFunction).

real ray_f(int k, Ray ray, real t, inout Tally tally) {
  count_evaluations(tally, 1u);
  return surface_f(k, along(ray.origin, ray.dir, t));
}
