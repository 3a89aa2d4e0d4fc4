// ---- sample_f_dfdt.glsl: the samples of a test that reads the slope (march_core.h,
// sample_at): f and df/dt at each end; and the Taylor rule on two of them (interval_tests.h,
// taylor_fires), which every such test applies.

Sample sample_at(int k, Ray ray, real t, inout Tally tally) {
  count_sample(tally);
  real3 p = along(ray.origin, ray.dir, t);
  real df = 0.0;
  real f = surface_f_dfdt(k, p, ray.dir, df);
  return Sample(t, f, df);
}

// A sign change, or the first-order expansions of f from a and from b, each taken to the
// midpoint, change sign: that catches a near-double root, f > 0 at both ends dipping below zero
// in between.
bool taylor_fires(Sample a, Sample b) {
  real m = 0.5 * (a.t + b.t);
  real ta = a.f + a.df * (m - a.t);
  real tb = b.f + b.df * (m - b.t);
  return sign_change(a.f, b.f) || sign_change(a.f, ta) || sign_change(b.f, tb);
}
