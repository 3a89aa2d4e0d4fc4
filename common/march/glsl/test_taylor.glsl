// ---- test_taylor.glsl: the `taylor` interval test (interval_tests.h): the Taylor rule
// (sample_f_dfdt.glsl) at the fixed step (fixed_step.glsl).

const bool kNeverMisses = false;

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  return taylor_fires(a, b);
}
