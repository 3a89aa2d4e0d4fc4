// The extension of a surface program to a ray segment, in interval or reduced affine
// arithmetic: the same SSA lines as the point code (emit.cpp), each value a Range or an Affine
// form, each operation the extension's function of its op. The point o + t d is formed once
// from t over [t0, t1]; the direction and every constant and parameter enter as points.
#include "common/codegen/dialect_table.h"
#include "common/codegen/emit.h"
#include "common/codegen/program_data.h"
#include "common/error.h"
#include "common/expr/text.h"

namespace isotrace::codegen {

namespace {

using expr::Instr;
using expr::Op;

const char* prefix_of(Extension e) {
  return e == Extension::range ? "r_" : "a_";
}

std::string point(Extension e, const std::string& value) {
  return std::string(prefix_of(e)) + "point(" + value + ")";
}

std::string extension_operand(const expr::Program& p, int i, const Dialect& d,
                              const std::vector<std::string>& params, Extension e) {
  const Instr& in = p.code.at(static_cast<std::size_t>(i));
  switch (in.op) {
    case Op::constant:
      return point(e, format_literal(in.value, d));
    case Op::input: {
      static const char* const kPoint[3] = {"x_ext", "y_ext", "z_ext"};
      if (in.index < 3) return kPoint[in.index];
      return point(e, d.inputs.at(static_cast<std::size_t>(in.index)));
    }
    case Op::param: {
      if (in.index < 0 || static_cast<std::size_t>(in.index) >= params.size())
        throw Error(expr::cat({"generated code uses parameter #", std::to_string(in.index),
                               " but only ", std::to_string(params.size()), " are named"}));
      return point(e, substitute(d.param, "field", param_field(params[in.index])));
    }
    default:
      return expr::cat({"v", std::to_string(i)});
  }
}

}  // namespace

std::string extension_function_of(Op op, Extension e) {
  return prefix_of(e) + std::string(expr::op_info(op).name);
}

std::string emit_extension_function(const expr::Program& p, const Dialect& d,
                                    const std::string& name, const std::vector<std::string>& params,
                                    Extension e) {
  if (p.outputs.size() != 1)
    throw Error("emit_extension_function: " + name + " needs a program of one output");
  const std::string q = d.function_qualifier.empty() ? "" : d.function_qualifier + " ";
  const std::string& T = e == Extension::range ? d.range_type : d.affine_type;
  const std::string pre = prefix_of(e);
  std::string out = q + T + " " + name + "(" + d.vec3 + " o, " + d.vec3 + " d, " + d.scalar +
                    " t0, " + d.scalar + " t1) {\n";
  out += expr::cat({"  ", T, " t_ext = ", pre, "segment(t0, t1);\n"});
  for (const char* c : {"x", "y", "z"})
    out += expr::cat({"  ", T, " ", c, "_ext = ", pre, "add(", pre, "point(o.", c, "), ", pre,
                      "mul(t_ext, ", pre, "point(d.", c, ")));\n"});
  for (std::size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::constant || in.op == Op::input || in.op == Op::param) continue;
    std::string rhs =
        extension_function_of(in.op, e) + "(" + extension_operand(p, in.a, d, params, e);
    if (in.b >= 0) rhs += ", " + extension_operand(p, in.b, d, params, e);
    out += expr::cat({"  ", T, " v", std::to_string(i), " = ", rhs, ");\n"});
  }
  out += "  return " + extension_operand(p, p.outputs[0], d, params, e) + ";\n}\n";
  return out;
}

}  // namespace isotrace::codegen
