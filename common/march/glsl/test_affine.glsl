// ---- test_affine.glsl: the `affine` test (interval_tests.h). The reduced affine extension of f
// over the segment (affine.glsl, the surface's generated f_affine), which keeps x, y, z
// correlated through t: tighter than intervals, so fewer leaves fire. Never misses a root, like
// `interval`; each extension costs one evaluation.

const bool kNeverMisses = true;

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  if (sign_change(a.f, b.f)) return true;
  count_evaluations(tally, 1u);
  return a_contains_zero(surface_f_affine(k, ray.origin, ray.dir, a.t, b.t));
}
