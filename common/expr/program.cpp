// Facts about a lowered program that the plan and the reports read.
#include "common/expr/program.h"

namespace isotrace::expr {

OpCounts Program::op_counts() const {
  OpCounts counts;
  for (const Instr& in : code) {
    switch (op_info(in.op).cost) {
      case CostKind::none:
        break;
      case CostKind::add_mul:
        ++counts.add_mul;
        break;
      case CostKind::div:
        ++counts.div;
        break;
      case CostKind::sqrt:
        ++counts.sqrt;
        break;
      case CostKind::transcendental:
        ++counts.transcendental;
        break;
      case CostKind::other:
        ++counts.other;
        break;
    }
  }
  return counts;
}

bool Program::reads_direction() const {
  for (const Instr& in : code)
    if (in.op == Op::input && in.index >= static_cast<int>(Input::dx)) return true;
  return false;
}

}  // namespace isotrace::expr
