// The table behind op_info(): one row per ISOTRACE_EXPR_OPS entry, in enum order.
#include "common/expr/ops.h"

#include <array>

namespace isotrace::expr {

namespace {

constexpr OpInfo kOpTable[] = {
#define ISOTRACE_OP_INFO(name, spelling, arity, cost) {#name, spelling, arity, CostKind::cost},
    ISOTRACE_EXPR_OPS(ISOTRACE_OP_INFO)
#undef ISOTRACE_OP_INFO
};

constexpr std::array<std::string_view, kInputCount> kInputNames = {"x", "y", "z", "dx", "dy", "dz"};

}  // namespace

const OpInfo& op_info(Op op) {
  return kOpTable[static_cast<int>(op)];
}

std::string_view input_name(Input in) {
  return kInputNames[static_cast<int>(in)];
}

}  // namespace isotrace::expr
