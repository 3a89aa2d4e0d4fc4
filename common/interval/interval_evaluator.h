// Runs an expression Program (common/expr/program.h) in interval arithmetic: every output
// encloses the values the program takes for all inputs in the given intervals.
#pragma once

#include <vector>

#include "common/expr/program.h"
#include "common/interval/interval.h"

namespace isotrace::interval {

class IntervalEvaluator {
 public:
  explicit IntervalEvaluator(const expr::Program& program);

  // inputs: expr::kInputCount values (x y z dx dy dz); params: the plan's parameter values,
  // taken as exact; outputs: program.outputs.size() values. Holds its scratch space, so a hot
  // loop allocates nothing; not safe to share between threads.
  void run(const IntervalValue* inputs, const double* params, IntervalValue* outputs);

  const expr::Program& program() const { return *program_; }

 private:
  const expr::Program* program_;
  std::vector<IntervalValue> values_;
};

}  // namespace isotrace::interval
