// ---- ray_poly.glsl: the `descartes` test's arithmetic (ray_poly.h): f along one ray as a
// polynomial in t, and Descartes' rule of signs on its Bernstein coefficients over [u0, u1].

const int kMaxRayDegree = 12;

struct RayPoly {
  float c[kMaxRayDegree + 1];
  int n;
  float t0;
};

float descartes_slack() {
  return 1.5e-5;
}

bool descartes_may_have_root(RayPoly p, float u0, float u1) {
  int n = p.n;
  float q[kMaxRayDegree + 1];
  float e[kMaxRayDegree + 1];
  for (int i = 0; i <= kMaxRayDegree; ++i) {
    q[i] = i <= n ? p.c[i] : 0.0;
    e[i] = abs(q[i]);
  }
  float au0 = abs(u0);
  for (int i = 0; i < n; ++i)
    for (int j = n - 1; j >= i; --j) {
      q[j] += u0 * q[j + 1];
      e[j] += au0 * e[j + 1];
    }
  float h = u1 - u0;
  float hj = 1.0;
  for (int j = 0; j <= n; ++j) {
    q[j] *= hj;
    e[j] *= hj;
    hj *= h;
  }
  float slack = descartes_slack();
  int last = 0;
  for (int i = 0; i <= n; ++i) {
    float b = 0.0, eb = 0.0, w = 1.0;
    for (int j = 0; j <= i; ++j) {
      b += w * q[j];
      eb += w * e[j];
      if (j < n) w *= float(i - j) / float(n - j);
    }
    if (!(abs(b) > slack * eb)) return true;
    int sgn = b > 0.0 ? 1 : -1;
    if (last != 0 && sgn != last) return true;
    last = sgn;
  }
  return false;
}
