// ---- refine_brent.glsl: the `brent` refiner (refiners.h; Brent 1973, Numerical Recipes
// zbrent). b is the best estimate, c the point across the root from it, a the previous b. Each
// step is inverse quadratic interpolation (the secant when a = c), accepted only well inside
// the bracket and shrinking faster than the step before last, else bisection; a step shorter
// than tol / 2 is taken as tol / 2 towards c, which closes the bracket. One evaluation a step.

Refined refine(int k, Ray ray, Bracket br, real tol, int max_iter, inout Tally tally) {
  real a = br.lo;
  real fa = br.f_lo;
  real b = br.hi;
  real fb = br.f_hi;
  real c = a;
  real fc = fa;
  real d = b - a;  // the last step
  real e = d;      // and the one before
  real half_tol = 0.5 * tol;
  int it = 0;
  // Each pass but the last evaluates once, so max_iter + 1 passes bound the loop.
  for (int pass = 0; pass <= max_iter; ++pass) {
    if (!sign_change(fb, fc)) {  // b crossed the root: a, the previous b, is beyond it
      c = a;
      fc = fa;
      d = b - a;
      e = d;
    }
    if (abs(fc) < abs(fb)) {  // b is the end with the smaller |f|
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    real xm = 0.5 * (c - b);
    if (fb == 0.0 || abs(xm) <= half_tol || it >= max_iter) break;
    if (abs(e) >= half_tol && abs(fa) > abs(fb)) {
      real s = fb / fa;
      real p;
      real q;
      if (a == c) {  // secant
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        real qa = fa / fc;
        real r = fb / fc;
        p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = abs(p);
      if (2.0 * p < min(3.0 * xm * q - abs(half_tol * q), abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    real next = b + (abs(d) > half_tol ? d : (xm > 0.0 ? half_tol : -half_tol));
    if (!(min(b, c) < next && next < max(b, c))) {
      // A step below the resolution of real: bisect, so the bracket still closes from c's side.
      next = 0.5 * (b + c);
      d = xm;
      e = d;
      if (!(min(b, c) < next && next < max(b, c))) break;  // no midpoint left
    }
    a = b;
    fa = fb;
    b = next;
    ++it;
    fb = ray_f(k, ray, b, tally);
  }
  if (fb == 0.0) return Refined(Bracket(b, b, fb, fb), b, it);
  Bracket outb = b < c ? Bracket(b, c, fb, fc) : Bracket(c, b, fc, fb);
  return Refined(outb, b, it);
}
