// ---- sample_f.glsl: the samples of a test that reads f alone (march_core.h, sample_at): they
// carry no slope (a refiner that reads one, newton, evaluates its own).

Sample sample_at(int k, Ray ray, real t, inout Tally tally) {
  count_sample(tally);
  real3 p = along(ray.origin, ray.dir, t);
  return Sample(t, surface_f(k, p), 0.0);
}
