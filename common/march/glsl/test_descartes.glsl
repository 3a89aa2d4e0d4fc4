// ---- test_descartes.glsl: the `descartes` test (interval_tests.h). The ray's polynomial,
// from the surface's generated ray_poly at the entry into its bounds, and Descartes' rule of
// signs on each step (ray_poly.glsl); the steps are the plan's, and a leaf at the split depth
// that may still hold a root is searched (search_leaf, march.glsl).

const bool kNeverMisses = true;

struct TestState {
  RayPoly poly;
};

void test_begin(int k, Ray ray, Sample a, inout TestState st, inout Tally tally) {
  surface_ray_poly(k, ray.origin + a.t * ray.dir, ray.dir, st.poly);
  st.poly.t0 = a.t;
  count_evaluations(tally, 1u);
}

float test_step(int k, Ray ray, Sample a, float t_end, inout TestState st, inout Tally tally) {
  return sc.march.step;
}

void test_check(int k, Sample a, Sample b, inout TestState st, inout Tally tally) {}

Bracket test_widen(TestState st, Bracket br) {
  return br;
}

bool test_fires(int k, Ray ray, Sample a, Sample b, inout TestState st, inout Tally tally) {
  if (sign_change(a.f, b.f)) return true;
  count_evaluations(tally, 1u);
  return descartes_may_have_root(st.poly, a.t - st.poly.t0, b.t - st.poly.t0);
}
