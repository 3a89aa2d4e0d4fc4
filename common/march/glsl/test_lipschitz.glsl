// ---- test_lipschitz.glsl: the `lipschitz` test (interval_tests.h): steps that cannot pass the
// first root. Sphere tracing by the surface's stated bound on |grad f|, each step checked
// against it; without one, segment tracing by the interval extension of df/dt over a candidate
// segment (range.glsl, the surface's generated f_slope_range), the next candidate twice the step
// taken. A slope without a finite bound gives the fixed step, counted as uncertain. Every step is
// at least the tolerance; the bracket is a sign change, refined from the anchor (the last sample
// a long step was taken from), where |f| stands above its rounding noise.

const bool kNeverMisses = false;

struct TestState {
  float delta;     // segment tracing: the next candidate segment's length
  float anchor_t;  // the last sample a long step was taken from
  float anchor_f;
};

void test_begin(int k, Ray ray, Sample a, inout TestState st, inout Tally tally) {
  st.delta = sc.march.step;
  st.anchor_t = a.t;
  st.anchor_f = a.f;
}

float distance_step(int k, Ray ray, Sample a, float t_end, inout TestState st, inout Tally tally) {
  float floor_step = sc.march.tolerance;
  float distance = abs(a.f);
  if (is_nan(distance)) return sc.march.step;  // f undefined here: no bound to step by
  float bound = sc.surfaces[k].lipschitz;
  if (bound > 0.0) return max(distance / bound, floor_step);
  float segment = min(st.delta, t_end - a.t);
  count_evaluations(tally, 1u);
  Range slope = surface_f_slope_range(k, ray.origin, ray.dir, a.t, a.t + segment);
  float lambda = max(abs(slope.lo), abs(slope.hi));
  if (is_nan(slope.lo) || is_nan(slope.hi) || lambda == infinity()) {
    ++tally.uncertain;
    st.delta = sc.march.step;
    return sc.march.step;
  }
  float h = max(lambda > 0.0 ? min(segment, distance / lambda) : segment, floor_step);
  st.delta = 2.0 * h;
  return h;
}

float test_step(int k, Ray ray, Sample a, float t_end, inout TestState st, inout Tally tally) {
  float h = distance_step(k, ray, a, t_end, st, tally);
  if (h >= 16.0 * sc.march.tolerance) {
    st.anchor_t = a.t;
    st.anchor_f = a.f;
  }
  return h;
}

// A step over which f changed by more than the stated bound allows breaks its promise.
void test_check(int k, Sample a, Sample b, inout TestState st, inout Tally tally) {
  float bound = sc.surfaces[k].lipschitz;
  if (!(bound > 0.0)) return;
  float allowed = bound * (b.t - a.t) * 1.001 + 1e-6 * (1.0 + abs(a.f));
  if (abs(b.f - a.f) > allowed) ++tally.uncertain;
}

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  return sign_change(a.f, b.f);
}

// [anchor, b] when the anchor has the sign of the near end, else the step's own bracket.
Bracket test_widen(TestState st, Bracket br) {
  if (st.anchor_t < br.lo && sign_change(st.anchor_f, br.f_hi) &&
      !sign_change(st.anchor_f, br.f_lo))
    return Bracket(st.anchor_t, br.hi, st.anchor_f, br.f_hi);
  return br;
}
