#include "common/reference/ray_function.h"

#include "common/interval/directed.h"

namespace isotrace::reference {

using interval::add_down;
using interval::add_up;
using interval::mul_down;
using interval::mul_up;

namespace {

// o + t d over t in [t.lo, t.hi] for one coordinate, with directed rounding: exact where the
// arithmetic is (a ray along an axis gives exact coordinates at round t).
Interval coordinate(double o, double d, Interval t) {
  const double a = d >= 0.0 ? t.lo : t.hi;
  const double b = d >= 0.0 ? t.hi : t.lo;
  return {add_down(o, mul_down(a, d)), add_up(o, mul_up(b, d))};
}

}  // namespace

RayFunction::RayFunction(const expr::SurfaceCode& code, const double* params)
    : f_(code.f), f_dfdt_(code.f_dfdt), grad_(code.grad), params_(params) {}

void RayFunction::set_ray(const std::array<double, 3>& origin, const std::array<double, 3>& dir) {
  origin_ = origin;
  dir_ = dir;
  // The direction enters df/dt = grad f . d as exact doubles: the ray is the one through these
  // very numbers.
  for (int k = 0; k < 3; ++k) inputs_[3 + k] = IntervalValue::point(dir[k]);
}

void RayFunction::load_point(Interval t) {
  for (int k = 0; k < 3; ++k) inputs_[k] = IntervalValue(coordinate(origin_[k], dir_[k], t));
}

IntervalValue RayFunction::f(Interval t) {
  load_point(t);
  IntervalValue out;
  f_.run(inputs_, params_, &out);
  ++evaluations_;
  return out;
}

void RayFunction::f_dfdt(Interval t, IntervalValue& f, IntervalValue& df_dt) {
  load_point(t);
  IntervalValue out[2];
  f_dfdt_.run(inputs_, params_, out);
  ++evaluations_;
  f = out[0];
  df_dt = out[1];
}

std::array<double, 3> RayFunction::gradient(double t) {
  load_point(Interval::point(t));
  IntervalValue g[3];
  grad_.run(inputs_, params_, g);
  return {g[0].hull().mid(), g[1].hull().mid(), g[2].hull().mid()};
}

}  // namespace isotrace::reference
