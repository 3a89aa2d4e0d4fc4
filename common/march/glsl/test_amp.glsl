// ---- test_amp.glsl: the `amp` test (interval_tests.h), adaptive marching points: the step is
// the fixed one scaled by a proximity measure (the first-order distance to a root against the
// step) and a horizon measure (how far the march has come into the bounds), within
// [step / 4, 2 step]; the Taylor rule (sample_f_dfdt.glsl) decides each interval.

const bool kNeverMisses = false;

struct TestState {
  float t_entry;  // where the march entered the bounds
};

void test_begin(int k, Ray ray, Sample a, inout TestState st, inout Tally tally) {
  st.t_entry = a.t;
}

float test_step(int k, Ray ray, Sample a, float t_end, inout TestState st, inout Tally tally) {
  float base = sc.march.step;
  float proximity = 1.0;
  float slope = abs(a.df);
  if (slope > 0.0 && !is_nan(a.f)) proximity = abs(a.f) / (slope * base);
  proximity = clamp(proximity, 0.25, 2.0);
  float horizon = clamp(1.0 + (a.t - st.t_entry) / (16.0 * base), 1.0, 2.0);
  return clamp(base * proximity * horizon, 0.25 * base, 2.0 * base);
}

void test_check(int k, Sample a, Sample b, inout TestState st, inout Tally tally) {}

Bracket test_widen(TestState st, Bracket br) {
  return br;
}

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  return taylor_fires(a, b);
}
