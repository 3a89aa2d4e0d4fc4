// Text forms of lowered programs, for `isotrace check` and for reading generated code.
#pragma once

#include <string>
#include <vector>

#include "common/expr/program.h"

namespace isotrace::expr {

// One SSA line per instruction ("v3 = mul v1 v2", "v0 = const 1.5", "v1 = input x",
// "v2 = param R"), then one line per output ("f = v7").
std::string print_program(const Program& program, const std::vector<std::string>& params);

// "add_mul 12, div 1, sqrt 0, transcendental 0, other 0 (total 13)".
std::string print_op_counts(const OpCounts& counts);

}  // namespace isotrace::expr
