#include "common/cpu/expr_surfaces.h"

#include <string>

#include "common/error.h"

namespace isotrace {

template <class R>
ExprSurfaces<R>::ExprSurfaces(const Plan& plan) : surfaces_(plan.surfaces.size()) {
  for (const Param& p : plan.params) params_.push_back(R(p.value));
  if (params_.empty()) params_.push_back(R(0));  // data() of an empty vector may be null
  for (size_t k = 0; k < plan.surfaces.size(); ++k) {
    const PlannedSurface& s = plan.surfaces[k];
    if (s.surface.kind != Surface::Kind::implicit) continue;
    const expr::SurfaceCode& code = s.code;
    if (code.f.outputs.size() != 1 || code.grad.outputs.size() != 3)
      throw Error("surface " + s.surface.name + " has no compiled expression", s.surface.where,
                  s.surface.name + ".f");
    surfaces_[k].f.emplace(code.f);
    surfaces_[k].grad.emplace(code.grad);
    surfaces_[k].f_range.emplace(code.f);
    surfaces_[k].f_affine.emplace(code.f);
    if (code.f_dfdt.outputs.size() == 2) {
      auto slope = std::make_shared<const expr::Program>(expr::slope_program(code));
      surfaces_[k].slope = slope;
      surfaces_[k].f_slope_range.emplace(*slope);
    }
    if (code.f_dfdt.outputs.size() == 2) surfaces_[k].f_dfdt.emplace(code.f_dfdt);
    if (code.ray_degree >= 0) {
      surfaces_[k].ray_poly.emplace(code.ray_poly);
      surfaces_[k].ray_degree = code.ray_degree;
    }
  }
}

template <class R>
R ExprSurfaces<R>::f(int k, core::Vec3<R> p) const {
  const R in[expr::kInputCount] = {p.x, p.y, p.z, R(0), R(0), R(0)};
  R out[1];
  surfaces_[k].f->run(in, params_.data(), out);
  return out[0];
}

template <class R>
void ExprSurfaces<R>::ray_poly(int k, core::Vec3<R> o, core::Vec3<R> d,
                               core::RayPoly<R>& out) const {
  std::optional<expr::Evaluator<R>>& poly = surfaces_[k].ray_poly;
  if (!poly) {
    out.n = 0;
    out.c[0] = R(__builtin_nan(""));
    return;
  }
  const R in[expr::kInputCount] = {o.x, o.y, o.z, d.x, d.y, d.z};
  poly->run(in, params_.data(), out.c);
  out.n = surfaces_[k].ray_degree;
}

template <class R>
R ExprSurfaces<R>::f_dfdt(int k, core::Vec3<R> p, core::Vec3<R> d, R& df_dt) const {
  const R in[expr::kInputCount] = {p.x, p.y, p.z, d.x, d.y, d.z};
  R out[2];
  surfaces_[k].f_dfdt->run(in, params_.data(), out);
  df_dt = out[1];
  return out[0];
}

template <class R>
core::Vec3<R> ExprSurfaces<R>::grad(int k, core::Vec3<R> p) const {
  const R in[expr::kInputCount] = {p.x, p.y, p.z, R(0), R(0), R(0)};
  R out[3];
  surfaces_[k].grad->run(in, params_.data(), out);
  return core::Vec3<R>{out[0], out[1], out[2]};
}

template <class R>
core::Range<R> ExprSurfaces<R>::f_range(int k, core::Vec3<R> o, core::Vec3<R> d, R t0, R t1) const {
  return surfaces_[k].f_range->run(o, d, t0, t1, params_.data());
}

template <class R>
core::Affine<R> ExprSurfaces<R>::f_affine(int k, core::Vec3<R> o, core::Vec3<R> d, R t0,
                                          R t1) const {
  return surfaces_[k].f_affine->run(o, d, t0, t1, params_.data());
}

template <class R>
core::Range<R> ExprSurfaces<R>::f_slope_range(int k, core::Vec3<R> o, core::Vec3<R> d, R t0,
                                              R t1) const {
  return surfaces_[k].f_slope_range->run(o, d, t0, t1, params_.data());
}

template class ExprSurfaces<float>;
template class ExprSurfaces<double>;

}  // namespace isotrace
