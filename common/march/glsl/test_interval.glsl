// ---- test_interval.glsl: the `interval` test (interval_tests.h). The interval extension of f
// over the segment (range.glsl, the surface's generated f_range): 0 outside it proves there is no
// root in [a, b], so no root is missed; a leaf at the split depth that still holds 0 is searched
// (search_leaf, march.glsl). Each extension costs one evaluation.

const bool kNeverMisses = true;

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  if (sign_change(a.f, b.f)) return true;
  count_evaluations(tally, 1u);
  return r_contains_zero(surface_f_range(k, ray.origin, ray.dir, a.t, b.t));
}
