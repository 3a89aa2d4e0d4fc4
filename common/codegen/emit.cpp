// The generic emitter: the same SSA lines for every dialect.
#include "common/codegen/emit.h"
#include "common/expr/text.h"

#include "common/codegen/dialect_table.h"
#include "common/codegen/program_data.h"
#include "common/error.h"

namespace isotrace::codegen {

namespace {

using expr::Instr;
using expr::Op;

// The text of value i at its use: leaves in place, computed values by name.
std::string operand(const expr::Program& p, int i, const Dialect& d,
                    const std::vector<std::string>& param_names) {
  const Instr& in = p.code.at(static_cast<std::size_t>(i));
  switch (in.op) {
    case Op::constant:
      return format_literal(in.value, d);
    case Op::input:
      return d.inputs.at(static_cast<std::size_t>(in.index));
    case Op::param: {
      if (in.index < 0 || static_cast<std::size_t>(in.index) >= param_names.size())
        throw Error(expr::cat({"generated code uses parameter #", std::to_string(in.index),
                               " but only ", std::to_string(param_names.size()), " are named"}));
      return substitute(d.param, "field", param_field(param_names[in.index]));
    }
    default: {
      std::string name = "v";
      name += std::to_string(i);
      return name;
    }
  }
}

std::string signature_line(const expr::Program& p, const Dialect& d, const FunctionSignature& s) {
  std::string line = d.function_qualifier.empty() ? "" : d.function_qualifier + " ";
  line += s.returned == 3 ? d.vec3 : d.scalar;
  line += " " + s.name + "(" + d.vec3 + " p";
  if (s.takes_direction) line += ", " + d.vec3 + " d";
  for (std::size_t k = static_cast<std::size_t>(s.returned); k < p.outputs.size(); ++k)
    line += expr::cat({", ", substitute(d.out_param, "name", p.output_names.at(k))});
  line += ")";
  return line;
}

}  // namespace

std::string emit_function(const expr::Program& p, const Dialect& d, const FunctionSignature& s,
                          const std::vector<std::string>& params) {
  if (s.returned != 1 && s.returned != 3)
    throw Error(expr::cat(
        {"emit_function: a function returns 1 or 3 values, not ", std::to_string(s.returned)}));
  if (p.outputs.size() < static_cast<std::size_t>(s.returned) ||
      p.output_names.size() != p.outputs.size())
    throw Error(expr::cat({"emit_function: ", s.name, " needs ", std::to_string(s.returned),
                           " named outputs, the program has ", std::to_string(p.outputs.size())}));
  if (p.reads_direction() && !s.takes_direction)
    throw Error("emit_function: " + s.name + " reads the ray direction but takes no d");

  std::string out = signature_line(p, d, s) + " {\n";
  // sin and cos of one value: one call where the dialect has one, at the first of the two.
  const std::vector<int> partner =
      d.sincos.empty() ? std::vector<int>(p.code.size(), -1) : expr::sincos_partners(p.code);
  for (std::size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::constant || in.op == Op::input || in.op == Op::param) continue;
    if (partner[i] >= 0) {
      if (partner[i] < static_cast<int>(i)) continue;  // written with its partner
      const bool sin_first = in.op == Op::sin;
      const std::string a = operand(p, in.a, d, params);
      const std::string first = operand(p, static_cast<int>(i), d, params);
      const std::string second = operand(p, partner[i], d, params);
      const std::string& sin_name = sin_first ? first : second;
      const std::string& cos_name = sin_first ? second : first;
      std::string call = substitute(d.sincos, "0", a);
      call = substitute(substitute(call, "1", sin_name), "2", cos_name);
      out += expr::cat({"  ", d.scalar, " ", first, ", ", second, ";\n  ", call, ";\n"});
      continue;
    }
    std::string rhs = d.ops[static_cast<int>(in.op)];
    if (rhs.empty())
      throw Error(substitute(d.missing_op_reason, "op", std::string(expr::op_info(in.op).name)));
    rhs = substitute(rhs, "0", operand(p, in.a, d, params));
    if (in.b >= 0) rhs = substitute(rhs, "1", operand(p, in.b, d, params));
    out += expr::cat(
        {"  ", d.scalar, " ", operand(p, static_cast<int>(i), d, params), " = ", rhs, ";\n"});
  }
  for (std::size_t k = static_cast<std::size_t>(s.returned); k < p.outputs.size(); ++k)
    out += expr::cat({"  ", p.output_names[k], " = ", operand(p, p.outputs[k], d, params), ";\n"});
  std::string result = operand(p, p.outputs[0], d, params);
  if (s.returned == 3) {
    result = d.vec3_ctor;
    for (int c = 0; c < 3; ++c)
      result = substitute(result, std::to_string(c), operand(p, p.outputs[c], d, params));
  }
  out += "  return " + result + ";\n}\n";
  return out;
}

}  // namespace isotrace::codegen
