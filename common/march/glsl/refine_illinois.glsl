// ---- refine_illinois.glsl: the `illinois` refiner (refiners.h): regula falsi with the Illinois
// modification. The next point is the zero of the chord through the bracket's ends, weighted by
// their f; an end kept through two chord steps in a row has its weight halved, so the bracket
// closes from both sides. The bracket keeps the true f (the validity check reads it). A chord
// zero outside the bracket, or NaN, gives way to a bisection step, which resets the weights;
// so do three chord steps that together failed to halve the bracket. Once two chord zeros agree
// to tol / 2, a probe past the newer closes the bracket onto it.

Refined refine(int k, Ray ray, Bracket br, real tol, int max_iter, inout Tally tally) {
  real g_lo = br.f_lo;
  real g_hi = br.f_hi;
  int kept = 0;  // the end the last chord step kept: -1 lo, +1 hi, 0 none (start, bisection)
  real mark = br.hi - br.lo;  // the width three chord steps ago
  int chords = 0;              // chord steps since then
  real t = 0.5 * (br.lo + br.hi);
  bool have_chord = false;  // t is the last chord step's point
  int it = 0;
  while (it < max_iter && br.hi - br.lo > tol) {
    real x = br.hi - g_hi * (br.hi - br.lo) / (g_hi - g_lo);
    bool chord = x > br.lo && x < br.hi;
    if (chords == 3) {  // three chord steps that did not halve the bracket: bisect once
      chord = chord && 2.0 * (br.hi - br.lo) <= mark;
      mark = br.hi - br.lo;
      chords = 0;
    }
    if (!chord) {
      x = 0.5 * (br.lo + br.hi);
      if (!(x > br.lo && x < br.hi)) break;  // no representable midpoint left
    }
    ++it;
    real fx = ray_f(k, ray, x, tally);
    narrow(br, x, fx);
    if (fx == 0.0) {
      t = x;
      break;
    }
    if (!chord) {
      t = x;
      g_lo = br.f_lo;
      g_hi = br.f_hi;
      kept = 0;
      continue;
    }
    // Two chord zeros in a row within tol / 2: a probe tol / 2 past the newer, towards the far
    // end, closes the bracket onto it; one that fails to means the chord stalled short of the
    // root (a multiple root), and the next step bisects.
    if (have_chord && abs(x - t) <= 0.5 * tol && br.hi - br.lo > tol) {
      real probe = x - br.lo < br.hi - x ? x + 0.5 * tol : x - 0.5 * tol;
      if (probe > br.lo && probe < br.hi) narrow(br, probe, ray_f(k, ray, probe, tally));
      if (br.hi - br.lo > tol) {
        chords = 3;
        mark = 0.0;
      }
    }
    t = x;
    have_chord = true;
    ++chords;
    if (br.lo == x) {  // x replaced lo: hi was kept
      g_lo = fx;
      if (kept == 1) g_hi = 0.5 * g_hi;
      kept = 1;
    } else {  // x replaced hi: lo was kept
      g_hi = fx;
      if (kept == -1) g_lo = 0.5 * g_lo;
      kept = -1;
    }
  }
  // The estimate stays inside the bracket, which a probe may have moved past it.
  return Refined(br, min(max(t, br.lo), br.hi), it);
}
