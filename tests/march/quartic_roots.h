// Real roots of a polynomial in long double by isolation: the roots of the derivative cut the
// range into pieces where the polynomial is monotone, and each piece with a sign change holds
// exactly one root, found by bisection to the resolution of long double. Slow and sure: the
// independent ground truth for the torus test.
#pragma once

#include <cmath>
#include <vector>

namespace isotrace::test {

using Poly = std::vector<long double>;  // coefficients, constant term first

inline long double evaluate(const Poly& p, long double x) {
  long double v = 0;
  for (size_t i = p.size(); i-- > 0;) v = v * x + p[i];
  return v;
}

inline Poly derivative(const Poly& p) {
  Poly d;
  for (size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * (long double)(i));
  return d;
}

// Sorted real roots of p in [lo, hi]; a root of even multiplicity that touches zero without
// a sign change is found only where p is exactly zero at a critical point.
inline std::vector<long double> real_roots(const Poly& p, long double lo, long double hi) {
  std::vector<long double> roots;
  if (p.size() < 2) return roots;
  std::vector<long double> cuts{lo};
  for (long double c : real_roots(derivative(p), lo, hi)) cuts.push_back(c);
  cuts.push_back(hi);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    long double a = cuts[i], b = cuts[i + 1];
    long double fa = evaluate(p, a), fb = evaluate(p, b);
    if (fa == 0) {
      if (roots.empty() || roots.back() != a) roots.push_back(a);
      continue;
    }
    if ((fa < 0) == (fb < 0)) continue;
    for (int it = 0; it < 200 && b - a > 0; ++it) {
      const long double m = (a + b) / 2;
      if (m <= a || m >= b) break;
      const long double fm = evaluate(p, m);
      if ((fm < 0) == (fa < 0)) {
        a = m;
        fa = fm;
      } else {
        b = m;
      }
    }
    roots.push_back((a + b) / 2);
  }
  if (evaluate(p, hi) == 0 && (roots.empty() || roots.back() != hi)) roots.push_back(hi);
  return roots;
}

}  // namespace isotrace::test
