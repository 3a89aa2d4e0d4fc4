// ---- refine_bisection.glsl: the `bisection` refiner (refiners.h). One evaluation per halving,
// so exactly ceil(log2(width / tol)) of them, fewer only at an exact zero or at the resolution
// of real.

Refined refine(int k, Ray ray, Bracket br, real tol, int max_iter, inout Tally tally) {
  int it = 0;
  while (it < max_iter && br.hi - br.lo > tol) {
    real m = 0.5 * (br.lo + br.hi);
    if (!(m > br.lo && m < br.hi)) break;  // no representable midpoint left
    ++it;
    narrow(br, m, ray_f(k, ray, m, tally));
  }
  return Refined(br, 0.5 * (br.lo + br.hi), it);
}
