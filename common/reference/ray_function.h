// One implicit surface restricted to one ray, as interval functions of t: f(o + [t] d) and
// df/dt over [t], every evaluation counted. The point o + [t] d is itself enclosed with outward
// rounding, so the enclosures hold for the real ray through the double origin and direction.
#pragma once

#include <array>
#include <cstdint>

#include "common/expr/surface_code.h"
#include "common/interval/interval_evaluator.h"

namespace isotrace::reference {

using interval::Interval;
using interval::IntervalValue;

class RayFunction {
 public:
  // `params` (the plan's values) and `code` must outlive this object.
  RayFunction(const expr::SurfaceCode& code, const double* params);

  void set_ray(const std::array<double, 3>& origin, const std::array<double, 3>& dir);

  // f over the points of the ray with t in `t`.
  IntervalValue f(Interval t);
  IntervalValue f(double t) { return f(Interval::point(t)); }
  // f and df/dt over the points with t in `t`, in one run of the f_dfdt program.
  void f_dfdt(Interval t, IntervalValue& f, IntervalValue& df_dt);
  // grad f at the point with parameter t (midpoints of the point enclosures).
  std::array<double, 3> gradient(double t);

  std::uint32_t evaluations() const { return evaluations_; }
  void reset_evaluations() { evaluations_ = 0; }

 private:
  void load_point(Interval t);

  interval::IntervalEvaluator f_;
  interval::IntervalEvaluator f_dfdt_;
  interval::IntervalEvaluator grad_;
  const double* params_;
  std::array<double, 3> origin_{0, 0, 0};
  std::array<double, 3> dir_{0, 0, 1};
  IntervalValue inputs_[expr::kInputCount];
  std::uint32_t evaluations_ = 0;
};

}  // namespace isotrace::reference
