// ---- fixed_step.glsl: the march of a test whose every step is the plan's fixed one
// (interval_tests.h, FixedStep): it keeps nothing from step to step, checks nothing, and
// refines the bracket it found as it is.

struct TestState {
  real unused;
};

void test_begin(int k, Ray ray, Sample a, inout TestState st, inout Tally tally) {
  st.unused = 0.0;
}

real test_step(int k, Ray ray, Sample a, real t_end, inout TestState st, inout Tally tally) {
  return sc.march.step;
}

void test_check(int k, Sample a, Sample b, inout TestState st, inout Tally tally) {}

Bracket test_widen(TestState st, Bracket br) {
  return br;
}
