// The whole front end for one surface: parse, build the simplified DAG, differentiate, lower.
// f, its gradient and df/dt live in one graph, so f_dfdt reuses f's sub-expressions.
#include "common/expr/surface_code.h"

#include "common/expr/graph.h"
#include "common/expr/limits.h"
#include "common/expr/ray_polynomial.h"
#include "common/expr/text.h"

namespace isotrace::expr {

SurfaceCode compile_surface(std::string_view text, const std::vector<std::string>& params,
                            const SourceLocation& where, const std::array<double, 3>& origin) {
  for (const std::string& name : params)
    if (is_reserved_name(name))
      throw Error(cat({"parameter name '", name,
                       "' is reserved: x, y, z, pi and the function names mean something in "
                       "expressions"}),
                  where);
  const std::unique_ptr<Ast> ast = parse(text, params, where);
  Graph g;
  const NodeId f = g.from_ast(*ast, origin);
  const NodeId gx = derivative(g, f, Input::x);
  const NodeId gy = derivative(g, f, Input::y);
  const NodeId gz = derivative(g, f, Input::z);
  // Along the ray o + t d: df/dt = grad f . d.
  const NodeId dt = g.add(g.add(g.mul(gx, g.input(Input::dx)), g.mul(gy, g.input(Input::dy))),
                          g.mul(gz, g.input(Input::dz)));

  SurfaceCode sc;
  sc.source = std::string(text);
  sc.simplified = print_node(g, f, params);
  sc.df_dx = print_node(g, gx, params);
  sc.df_dy = print_node(g, gy, params);
  sc.df_dz = print_node(g, gz, params);
  sc.df_dt = print_node(g, dt, params);
  sc.f = lower(g, {f}, {"f"});
  sc.f_dfdt = lower(g, {f, dt}, {"f", "df_dt"});
  sc.grad = lower(g, {gx, gy, gz}, {"gx", "gy", "gz"});
  RayPolynomial poly = ray_polynomial(g, f);
  sc.ray_degree = poly.degree;
  sc.not_polynomial = std::move(poly.not_polynomial);
  sc.ray_poly = std::move(poly.coefficients);
  const int transcendental = sc.f.op_counts().transcendental +
                             sc.f_dfdt.op_counts().transcendental +
                             sc.grad.op_counts().transcendental;
  if (transcendental > kMaxTranscendentalOps)
    throw expression_error(
        cat({"expression too costly to compile: f, df/dt and the gradient need ",
             std::to_string(transcendental),
             " transcendental operations (sin, cos, exp, log, pow, ...) together, at most ",
             std::to_string(kMaxTranscendentalOps), " are supported"}),
        text, 0, where);
  return sc;
}

Program slope_program(const SurfaceCode& code) {
  if (code.f_dfdt.outputs.size() != 2)
    throw Error("no program of df/dt was compiled for this surface");
  Program p = code.f_dfdt;
  p.outputs = {p.outputs[1]};
  p.output_names = {"df_dt"};
  return p;
}

}  // namespace isotrace::expr
