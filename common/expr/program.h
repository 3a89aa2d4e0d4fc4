// The lowered form of an expression: straight-line SSA code. Instruction i defines value v_i
// from earlier values only; identical sub-expressions appear once. Both emitters (GLSL, CUDA)
// print these lines and both evaluators (float, double) run them.
#pragma once

#include <string>
#include <vector>

#include "common/expr/ops.h"

namespace isotrace::expr {

struct Instr {
  Op op = Op::constant;
  int a = -1;          // first operand (index of an earlier instruction), -1 if none
  int b = -1;          // second operand, -1 if none
  double value = 0.0;  // Op::constant
  int index = -1;      // Op::input: int(Input); Op::param: index into the plan's parameters
};

struct OpCounts {
  int add_mul = 0;
  int div = 0;
  int sqrt = 0;
  int transcendental = 0;
  int other = 0;  // abs, min, max, floor, sign
  // Of the transcendentals, pairs of sin and cos of one value: counted twice above, and
  // computed by one sincos where the dialect has it (codegen/emit.cpp); their argument scaling
  // is shared (counted_work.cpp charges the pair two SFU results and one multiply).
  int sincos_pairs = 0;
  int total() const { return add_mul + div + sqrt + transcendental + other; }
};

// For each instruction, the index of its sin/cos partner: the cos of the same operand for a sin,
// the sin for a cos; -1 for every other instruction and for a sin or cos without one.
std::vector<int> sincos_partners(const std::vector<Instr>& code);

struct Program {
  std::vector<Instr> code;
  std::vector<int> outputs;               // indices into code
  std::vector<std::string> output_names;  // e.g. {"f"}, {"f", "df_dt"}, {"gx", "gy", "gz"}

  // Operations executed by one evaluation of all outputs (constants, inputs, params are free).
  OpCounts op_counts() const;
  // True when any instruction reads the ray direction (dx, dy, dz).
  bool reads_direction() const;
};

// The same program in an order that keeps few values live at once (schedule.cpp): the same
// instructions, outputs and values; leaves first, then a greedy order that frees registers.
Program schedule_for_registers(const Program& program);
// The most values (not constants, inputs or parameters) live at once when `program` runs in
// its order: what schedule_for_registers lowers. An output is live from its definition on.
int max_live_values(const Program& program);

// Runs a Program. Holds its scratch space so a hot loop allocates nothing.
// Instantiated for float (what the GPU paths compute) and double.
template <class R>
class Evaluator {
 public:
  explicit Evaluator(const Program& program);
  // inputs: x y z dx dy dz (kInputCount values); params: the plan's parameter values;
  // outputs: program.outputs.size() values.
  void run(const R* inputs, const R* params, R* outputs);
  // Every instruction's value from the last run (index = instruction), for error analysis.
  const std::vector<R>& values() const { return values_; }

 private:
  const Program* program_;
  std::vector<R> values_;
};

extern template class Evaluator<float>;
extern template class Evaluator<double>;

}  // namespace isotrace::expr
