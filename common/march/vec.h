// The marching core's own small vector: GLM cannot be included under NVRTC, and the CUDA code
// generator emits `Vec3f{a, b, c}` and `p.x` member access, so the layout is exactly three
// public members and aggregate initialisation.
#pragma once

#include "common/march/core_math.h"

namespace isotrace::core {

template <class R>
struct Vec3 {
  R x, y, z;
};

using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;

template <class R>
ISOTRACE_HD inline Vec3<R> operator+(Vec3<R> a, Vec3<R> b) {
  return Vec3<R>{a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class R>
ISOTRACE_HD inline Vec3<R> operator-(Vec3<R> a, Vec3<R> b) {
  return Vec3<R>{a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class R>
ISOTRACE_HD inline Vec3<R> operator-(Vec3<R> a) {
  return Vec3<R>{-a.x, -a.y, -a.z};
}
template <class R>
ISOTRACE_HD inline Vec3<R> operator*(Vec3<R> a, R s) {
  return Vec3<R>{a.x * s, a.y * s, a.z * s};
}
template <class R>
ISOTRACE_HD inline Vec3<R> operator*(R s, Vec3<R> a) {
  return Vec3<R>{a.x * s, a.y * s, a.z * s};
}
// Component-wise product: colour times colour.
template <class R>
ISOTRACE_HD inline Vec3<R> operator*(Vec3<R> a, Vec3<R> b) {
  return Vec3<R>{a.x * b.x, a.y * b.y, a.z * b.z};
}
template <class R>
ISOTRACE_HD inline Vec3<R>& operator+=(Vec3<R>& a, Vec3<R> b) {
  a = a + b;
  return a;
}

template <class R>
ISOTRACE_HD inline R dot(Vec3<R> a, Vec3<R> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class R>
ISOTRACE_HD inline Vec3<R> cross(Vec3<R> a, Vec3<R> b) {
  return Vec3<R>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R>
ISOTRACE_HD inline R length(Vec3<R> a) {
  return core_sqrt(dot(a, a));
}
// A zero (or NaN) vector stays zero instead of becoming NaN: a degenerate gradient then shades
// as ambient only, which is visible but harmless.
template <class R>
ISOTRACE_HD inline Vec3<R> normalize(Vec3<R> a) {
  const R len = length(a);
  if (!(len > R(0))) return Vec3<R>{R(0), R(0), R(0)};
  return a * (R(1) / len);
}

// A point on the ray o + t d.
template <class R>
ISOTRACE_HD inline Vec3<R> along(Vec3<R> o, Vec3<R> d, R t) {
  return Vec3<R>{o.x + t * d.x, o.y + t * d.y, o.z + t * d.z};
}

}  // namespace isotrace::core
