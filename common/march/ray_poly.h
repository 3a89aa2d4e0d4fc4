// The `descartes` test's arithmetic (interval_tests.h): f along one ray as a polynomial in t,
// and the number of its roots in [u0, u1] bounded by Descartes' rule of signs.
//
// On [u0, u1] write p(u0 + h s), h = u1 - u0, in the Bernstein basis of degree n over s in
// [0, 1]. The sign variations V of those coefficients bound the number of roots in (u0, u1) and
// have its parity (Descartes' rule after the Moebius map s -> s / (1 - s), which turns the
// Bernstein coefficients into the power coefficients of (1 + s)^n p(...) on (0, inf); see
// Eigenwillig, "Real root isolation for exact and approximate polynomials using Descartes'
// rule of signs", 2008, ch. 2). V = 0: no root; otherwise the interval may hold one and is split
// or searched as the never-missing tests' are.
//
// In float the coefficients are not exact. Each carries a scale, the sum of the magnitudes of
// the terms it was computed from; a coefficient smaller than kDescartesSlack times its scale
// has no trusted sign and counts as a possible variation. Errors in the per-ray coefficients
// themselves (their generated program) are not bounded: unlike `interval` and `affine`, the
// test is exact only in exact arithmetic, which the hard cases measure.
//
// Self-contained like the rest of the core (NVRTC compiles it). Twin: glsl/ray_poly.glsl.
#pragma once

#include "common/march/core_math.h"

namespace isotrace::core {

// The highest degree in t (expr::kMaxRayDegree, which the plan checks).
constexpr int kMaxRayDegree = 12;

// Power coefficients c[0..n] of f(o + t d) for one ray and surface, in t measured from t0.
template <class R>
struct RayPoly {
  R c[kMaxRayDegree + 1];
  int n;  // the degree; the coefficients above it are unused
  R t0;
};

// About 2^-16: far above the rounding of the O(n^2) operations below for n <= 12 in float
// (each coefficient is a sum of at most 2^n weighted terms), far below any coefficient that
// decides a sign in the scenes measured.
template <class R>
ISOTRACE_HD inline R descartes_slack() {
  return R(1.5e-5);
}

// True when p may have a root in [t0 + u0, t0 + u1]: a Bernstein coefficient of each sign, or
// one without a trusted sign. `u0` and `u1` are measured from p.t0.
template <class R>
ISOTRACE_HD inline bool descartes_may_have_root(const RayPoly<R>& p, R u0, R u1) {
  const int n = p.n;
  R q[kMaxRayDegree + 1];
  R e[kMaxRayDegree + 1];
  for (int i = 0; i <= kMaxRayDegree; ++i) {
    q[i] = i <= n ? p.c[i] : R(0);
    e[i] = core_abs(q[i]);
  }
  // Taylor shift to u0 (Horner's scheme, n(n+1)/2 multiply-adds): q becomes p(u0 + s).
  const R au0 = core_abs(u0);
  for (int i = 0; i < n; ++i)
    for (int j = n - 1; j >= i; --j) {
      q[j] += u0 * q[j + 1];
      e[j] += au0 * e[j + 1];
    }
  // Scale to [0, 1]: q_j h^j.
  const R h = u1 - u0;
  R hj = R(1);
  for (int j = 0; j <= n; ++j) {
    q[j] *= hj;
    e[j] *= hj;
    hj *= h;
  }
  // Bernstein coefficients b_i = sum_{j <= i} C(i, j) / C(n, j) q_j, counted as they come.
  const R slack = descartes_slack<R>();
  int last = 0;
  for (int i = 0; i <= n; ++i) {
    R b = R(0), eb = R(0), w = R(1);
    for (int j = 0; j <= i; ++j) {
      b += w * q[j];
      eb += w * e[j];
      if (j < n) w *= R(i - j) / R(n - j);
    }
    if (!(core_abs(b) > slack * eb)) return true;  // no trusted sign (NaN included)
    const int sign = b > R(0) ? 1 : -1;
    if (last != 0 && sign != last) return true;
    last = sign;
  }
  return false;
}

}  // namespace isotrace::core
