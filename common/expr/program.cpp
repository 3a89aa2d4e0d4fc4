// Facts about a lowered program that the plan and the reports read.
#include "common/expr/program.h"

namespace isotrace::expr {

std::vector<int> sincos_partners(const std::vector<Instr>& code) {
  std::vector<int> partner(code.size(), -1);
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (code[i].op != Op::sin) continue;
    for (std::size_t j = 0; j < code.size(); ++j)
      if (code[j].op == Op::cos && code[j].a == code[i].a && partner[j] < 0) {
        partner[i] = static_cast<int>(j);
        partner[j] = static_cast<int>(i);
        break;
      }
  }
  return partner;
}

OpCounts Program::op_counts() const {
  OpCounts counts;
  for (int p : sincos_partners(code))
    if (p >= 0) ++counts.sincos_pairs;
  counts.sincos_pairs /= 2;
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
