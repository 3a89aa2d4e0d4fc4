// ---- refine_newton.glsl: the `newton` refiner (refiners.h; Numerical Recipes, rtsafe): Newton
// on f along the ray with df/dt from the surface's derivative code, safeguarded by the bracket.
// A Newton point outside the bracket (or NaN), or a step more than half the step before last,
// gives way to bisection; every point narrows the bracket. Once the next step is within tol / 2,
// one probe tol / 2 past the Newton point towards the far end closes the bracket onto it.

// f and df/dt at t (march_core.h, RayFunction::with_slope): two evaluations in the tally, f's
// and its derivative's.
real ray_f_dfdt(int k, Ray ray, real t, out real df_dt, inout Tally tally) {
  count_evaluations(tally, 2u);
  return surface_f_dfdt(k, along(ray.origin, ray.dir, t), ray.dir, df_dt);
}

Refined refine(int k, Ray ray, Bracket br, real tol, int max_iter, inout Tally tally) {
  real step_before = br.hi - br.lo;  // rtsafe's dxold
  real step_last = step_before;      // and its dx
  real x = 0.5 * (br.lo + br.hi);
  if (!(max_iter > 0 && br.hi - br.lo > tol && x > br.lo && x < br.hi)) return Refined(br, x, 0);
  real df = 0.0;
  real fx = ray_f_dfdt(k, ray, x, df, tally);
  int it = 1;
  narrow(br, x, fx);
  while (fx != 0.0 && it < max_iter && br.hi - br.lo > tol) {
    real next = x - fx / df;
    real step = abs(next - x);
    bool newton = next > br.lo && next < br.hi && 2.0 * step <= step_before;
    ++it;
    if (next >= br.lo && next <= br.hi && step <= 0.5 * tol) {
      // Converged: a probe tol / 2 past `next`, towards the far end, closes the bracket onto
      // it; where it does not, `next` is evaluated, or bisection takes over.
      real probe = next - br.lo < br.hi - next ? next + 0.5 * tol : next - 0.5 * tol;
      if (probe > br.lo && probe < br.hi) narrow(br, probe, ray_f(k, ray, probe, tally));
      if (br.hi - br.lo <= tol) {
        x = next;
        break;
      }
      newton = next > br.lo && next < br.hi;
    }
    if (!newton) {
      next = 0.5 * (br.lo + br.hi);
      if (!(next > br.lo && next < br.hi)) break;  // no representable midpoint left
      step = 0.5 * (br.hi - br.lo);
    }
    step_before = step_last;
    step_last = step;
    x = next;
    fx = ray_f_dfdt(k, ray, x, df, tally);
    narrow(br, x, fx);
  }
  return Refined(br, x, it);
}
