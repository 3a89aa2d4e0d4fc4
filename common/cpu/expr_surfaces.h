// The surfaces of a Plan as the marching core's S parameter (march_core.h), evaluated on the
// host by the SSA interpreter. The float instantiation rounds every operation to float, as the
// GPU paths do; double serves tests and reference experiments.
//
// Not thread-safe: the evaluators keep scratch space so that a hot loop allocates nothing, and
// the core's const calls write into it. Build one ExprSurfaces per thread.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "common/cpu/extension_evaluator.h"
#include "common/expr/program.h"
#include "common/march/ray_poly.h"
#include "common/march/vec.h"
#include "common/plan.h"

namespace isotrace {

template <class R>
class ExprSurfaces {
 public:
  // Keeps pointers into `plan`, which must outlive this object.
  explicit ExprSurfaces(const Plan& plan);

  R f(int k, core::Vec3<R> p) const;
  R f_dfdt(int k, core::Vec3<R> p, core::Vec3<R> d, R& df_dt) const;
  core::Vec3<R> grad(int k, core::Vec3<R> p) const;
  // f over o + [t0, t1] d in interval arithmetic (the `interval` test) and in reduced affine
  // arithmetic (the `affine` test).
  core::Range<R> f_range(int k, core::Vec3<R> o, core::Vec3<R> d, R t0, R t1) const;
  core::Affine<R> f_affine(int k, core::Vec3<R> o, core::Vec3<R> d, R t0, R t1) const;
  // df/dt over o + [t0, t1] d in interval arithmetic (segment tracing, the `lipschitz` test).
  core::Range<R> f_slope_range(int k, core::Vec3<R> o, core::Vec3<R> d, R t0, R t1) const;
  // f(o + t d) as a polynomial in t (the `descartes` test): its degree and coefficients; a
  // surface without one gets degree 0 and a NaN coefficient, as on the GPU paths.
  void ray_poly(int k, core::Vec3<R> o, core::Vec3<R> d, core::RayPoly<R>& out) const;

 private:
  struct Programs {
    std::optional<expr::Evaluator<R>> f, f_dfdt, grad;
    std::optional<RangeEvaluator<R>> f_range;
    std::optional<AffineEvaluator<R>> f_affine;
    // df/dt alone, from the program of f and df/dt; shared so that a copy of this object still
    // points its evaluator at a live program.
    std::shared_ptr<const expr::Program> slope;
    std::optional<RangeEvaluator<R>> f_slope_range;
    std::optional<expr::Evaluator<R>> ray_poly;  // outputs c0 ... c<degree>
    int ray_degree = -1;
  };
  mutable std::vector<Programs> surfaces_;  // index k; empty programs for analytic surfaces
  std::vector<R> params_;
};

extern template class ExprSurfaces<float>;
extern template class ExprSurfaces<double>;

}  // namespace isotrace
