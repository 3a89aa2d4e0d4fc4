// ---- refine_ridders.glsl: the `ridders` refiner (refiners.h; Numerical Recipes, zriddr).
// Each step evaluates the midpoint m, then the root x of the exponential fit through lo, m, hi;
// the bracket keeps the tightest sign change among them, so it at least halves each step while x
// converges quadratically. A rounded x outside the bracket (or NaN) is dropped. Once x stops
// moving (|x - x_prev| <= tol) while the bracket is still wide, one probe half a tolerance past
// x on its far side closes the bracket onto the root.

Refined refine(int k, Ray ray, Bracket br, real tol, int max_iter, inout Tally tally) {
  real t = 0.5 * (br.lo + br.hi);
  real x_prev = 0.0;
  bool have_prev = false;
  int it = 0;
  while (it < max_iter && br.hi - br.lo > tol) {
    real lo = br.lo;
    real f_lo = br.f_lo;
    real f_hi = br.f_hi;
    real m = 0.5 * (br.lo + br.hi);
    if (!(m > br.lo && m < br.hi)) break;
    ++it;
    real fm = ray_f(k, ray, m, tally);
    t = m;
    narrow(br, m, fm);
    if (fm == 0.0) break;
    real s = sqrt(fm * fm - f_lo * f_hi);
    if (!(s > 0.0)) continue;
    real x = m + (m - lo) * ((f_lo >= f_hi ? 1.0 : -1.0) * fm / s);
    if (!(x >= br.lo && x <= br.hi)) continue;  // outside (rounding) or NaN: bisection only
    t = x;
    if (x > br.lo && x < br.hi) {  // at an end, x was evaluated already
      real fx = ray_f(k, ray, x, tally);
      narrow(br, x, fx);
      if (fx == 0.0) break;
    }
    if (have_prev && abs(x - x_prev) <= tol && br.hi - br.lo > tol) {
      real probe = x - br.lo < br.hi - x ? x + 0.5 * tol : x - 0.5 * tol;
      if (probe > br.lo && probe < br.hi) narrow(br, probe, ray_f(k, ray, probe, tally));
    }
    x_prev = x;
    have_prev = true;
  }
  return Refined(br, t, it);
}
