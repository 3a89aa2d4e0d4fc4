#include "common/interval/interval_evaluator.h"

#include "common/interval/interval_ops.h"

namespace isotrace::interval {

IntervalEvaluator::IntervalEvaluator(const expr::Program& program)
    : program_(&program), values_(program.code.size()) {}

void IntervalEvaluator::run(const IntervalValue* inputs, const double* params,
                            IntervalValue* outputs) {
  const std::vector<expr::Instr>& code = program_->code;
  for (size_t i = 0; i < code.size(); ++i) {
    const expr::Instr& in = code[i];
    switch (in.op) {
      // Constants are the program's doubles, taken as exact: the surface is defined by the
      // program every path runs, not by the decimal text it was parsed from.
      case expr::Op::constant:
        values_[i] = IntervalValue::point(in.value);
        break;
      case expr::Op::input:
        values_[i] = inputs[in.index];
        break;
      case expr::Op::param:
        values_[i] = IntervalValue::point(params[in.index]);
        break;
      case expr::Op::mul:
        // CSE makes x*x one value used twice; interval multiplication cannot know that the two
        // factors are the same point, squaring can (the torus is all squares).
        values_[i] = in.a == in.b ? square(values_[in.a]) : mul(values_[in.a], values_[in.b]);
        break;
      default: {
        static const IntervalValue kNone;
        const IntervalValue& a = in.a >= 0 ? values_[in.a] : kNone;
        const IntervalValue& b = in.b >= 0 ? values_[in.b] : kNone;
        values_[i] = apply(in.op, a, b);
      }
    }
  }
  for (size_t k = 0; k < program_->outputs.size(); ++k) outputs[k] = values_[program_->outputs[k]];
}

}  // namespace isotrace::interval
