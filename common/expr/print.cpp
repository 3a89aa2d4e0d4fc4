// The SSA listing printed by `isotrace check`.
#include "common/expr/print.h"
#include "common/expr/text.h"

#include "common/expr/ast.h"

namespace isotrace::expr {

namespace {

// Appends "v<i>". (Built with append, not "v" + to_string: GCC 12 warns falsely on that.)
void value_name(std::string& out, int i) {
  out += 'v';
  out += std::to_string(i);
}

}  // namespace

std::string print_program(const Program& program, const std::vector<std::string>& params) {
  std::string out;
  for (std::size_t i = 0; i < program.code.size(); ++i) {
    const Instr& in = program.code[i];
    value_name(out, static_cast<int>(i));
    out += " = ";
    switch (in.op) {
      case Op::constant:
        out += "const ";
        out += format_number(in.value);
        break;
      case Op::input:
        out += "input ";
        out += input_name(static_cast<Input>(in.index));
        break;
      case Op::param:
        out += "param ";
        if (in.index >= 0 && static_cast<std::size_t>(in.index) < params.size()) {
          out += params[static_cast<std::size_t>(in.index)];
        } else {
          out += '#';
          out += std::to_string(in.index);
        }
        break;
      default:
        out += op_info(in.op).name;
        out += ' ';
        value_name(out, in.a);
        if (in.b >= 0) {
          out += ' ';
          value_name(out, in.b);
        }
        break;
    }
    out += '\n';
  }
  for (std::size_t k = 0; k < program.outputs.size(); ++k) {
    if (k < program.output_names.size()) {
      out += program.output_names[k];
    } else {
      out += "out";
      out += std::to_string(k);
    }
    out += " = ";
    value_name(out, program.outputs[k]);
    out += '\n';
  }
  return out;
}

std::string print_op_counts(const OpCounts& c) {
  using std::to_string;
  return cat({"add_mul ", to_string(c.add_mul), ", div ", to_string(c.div), ", sqrt ",
              to_string(c.sqrt), ", transcendental ", to_string(c.transcendental), ", other ",
              to_string(c.other), " (total ", to_string(c.total()), ")",
              // Only where there are any, so a program without them prints what it printed.
              c.sincos_pairs ? "; " + to_string(c.sincos_pairs) + " sin/cos pair(s) of one argument"
                             : ""});
}

}  // namespace isotrace::expr
