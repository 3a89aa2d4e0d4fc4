// The interpreter for lowered programs. The float instantiation rounds every operation to
// float, as the GPU paths do, so the cpu path sees the same arithmetic as the shaders.
#include "common/expr/program.h"
#include "common/expr/semantics.h"

namespace isotrace::expr {

template <class R>
Evaluator<R>::Evaluator(const Program& program)
    : program_(&program), values_(program.code.size(), R(0)) {}

template <class R>
void Evaluator<R>::run(const R* inputs, const R* params, R* outputs) {
  const std::vector<Instr>& code = program_->code;
  R* v = values_.data();
  for (std::size_t i = 0; i < code.size(); ++i) {
    const Instr& in = code[i];
    switch (in.op) {
      case Op::constant:
        v[i] = static_cast<R>(in.value);
        break;
      case Op::input:
        v[i] = inputs[in.index];
        break;
      case Op::param:
        v[i] = params[in.index];
        break;
      default:
        v[i] = apply_op<R>(in.op, v[in.a], in.b >= 0 ? v[in.b] : R(0));
        break;
    }
  }
  for (std::size_t k = 0; k < program_->outputs.size(); ++k) outputs[k] = v[program_->outputs[k]];
}

template class Evaluator<float>;
template class Evaluator<double>;

}  // namespace isotrace::expr
