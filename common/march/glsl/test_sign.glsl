// ---- test_sign.glsl: the `sign` interval test (interval_tests.h). A root may lie in [a, b]
// only where f changes sign; the samples carry f alone (sample_f.glsl), at the fixed step
// (fixed_step.glsl).

const bool kNeverMisses = false;

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  return sign_change(a.f, b.f);
}
