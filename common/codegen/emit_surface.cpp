// The generated functions of one implicit surface, with stable names (f_<k>, f_dfdt_<k>,
// grad_f_<k>) that the hand-written marching templates call.
#include "common/codegen/emit.h"
#include "common/expr/print.h"
#include "common/expr/text.h"

namespace isotrace::codegen {

namespace {

// Expressions in comments are kept to one line of bounded length: the SSA body below them is
// the exact code, the comment is there to be read.
std::string comment_text(const std::string& text) {
  constexpr std::size_t kMaxChars = 240;
  std::string s;
  for (char c : text) s += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  if (s.size() > kMaxChars) s = s.substr(0, kMaxChars) + " ...";
  return s;
}

std::string cost_comment(const expr::Program& p) {
  return expr::cat({"// cost per call: ", expr::print_op_counts(p.op_counts()), "\n"});
}

}  // namespace

std::string emit_surface_functions(const expr::SurfaceCode& surface, int k, const Dialect& d,
                                   const std::vector<std::string>& param_names, bool with_dfdt) {
  const std::string n = std::to_string(k);
  std::string out;
  out += expr::cat({"// Surface ", n, ": f = ", comment_text(surface.source), "\n"});
  out += expr::cat({"// simplified: ", comment_text(surface.simplified), "\n"});
  out += cost_comment(surface.f);
  out += emit_function(surface.f, d, {"f_" + n, false, 1}, param_names);

  if (with_dfdt) {
    out += "\n// Surface " + n + ": f and its derivative along the ray p + t d,\n";
    out += expr::cat({"// df/dt = ", comment_text(surface.df_dt), "\n"});
    out += cost_comment(surface.f_dfdt);
    out += emit_function(surface.f_dfdt, d, {"f_dfdt_" + n, true, 1}, param_names);
  }

  out += "\n// Surface " + n + ": gradient (normals).\n";
  out += expr::cat({"// df/dx = ", comment_text(surface.df_dx), "\n"});
  out += expr::cat({"// df/dy = ", comment_text(surface.df_dy), "\n"});
  out += expr::cat({"// df/dz = ", comment_text(surface.df_dz), "\n"});
  out += cost_comment(surface.grad);
  out += emit_function(surface.grad, d, {"grad_f_" + n, false, 3}, param_names);
  return out;
}

std::string emit_ray_poly_function(const expr::SurfaceCode& surface, int k, const Dialect& d,
                                   const std::vector<std::string>& param_names) {
  if (surface.ray_degree < 0) return "";
  const std::string n = std::to_string(k);
  std::string out = expr::cat({"// Surface ", n, ": f(p + t d) = c0 + c1 t + ... , of degree ",
                               std::to_string(surface.ray_degree), " in t.\n"});
  out += cost_comment(surface.ray_poly);
  out += emit_function(surface.ray_poly, d, {"ray_poly_" + n, true, 1}, param_names);
  return out;
}

}  // namespace isotrace::codegen
