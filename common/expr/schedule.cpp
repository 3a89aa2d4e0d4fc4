// The order of a program's instructions, chosen so that few values are live at once.
//
// Node ids are interned in the order the graph was built: all of f, then each derivative. A
// program of several outputs printed in that order computes every sub-expression of f before
// the derivative needs it again, so each one stays live across the rest of f: blobby-75's
// f_dfdt held its 75 exponentials at once, and ptxas gave the kernel 255 registers and 8 warps
// of 64 (docs/design.md "Instruction order"). No compiler in the chain reorders a straight line
// of this length for register pressure (NVVM keeps the order; ptxas schedules for latency within
// it), so the program comes in an order that needs few registers.
//
// A greedy list scheduler: of the instructions whose operands are computed, take the one whose
// operands most often have no use after it (each such operand frees its register), ties to the
// one made ready last (depth first: finish what was just started), then to the lowest index (the
// source's order). Leaves (constants, inputs, parameters) are printed inline, hold no register
// of their own here, and come first in the order they had. The values, operations and outputs
// are the program's own; only the order of independent instructions changes, so every
// evaluation gives the same numbers bit for bit.
#include <algorithm>
#include <queue>
#include <tuple>
#include <vector>

#include "common/expr/program.h"

namespace isotrace::expr {
namespace {

bool is_leaf(const Instr& in) {
  return in.op == Op::constant || in.op == Op::input || in.op == Op::param;
}

// The distinct operands of an instruction (v * v reads v once).
std::vector<int> operands_of(const Instr& in) {
  std::vector<int> ops;
  if (in.a >= 0) ops.push_back(in.a);
  if (in.b >= 0 && in.b != in.a) ops.push_back(in.b);
  return ops;
}

}  // namespace

Program schedule_for_registers(const Program& program) {
  const std::vector<Instr>& code = program.code;
  const int n = static_cast<int>(code.size());
  // users[j]: the instructions that read j (each once); remaining[j]: those not yet placed.
  std::vector<std::vector<int>> users(static_cast<std::size_t>(n));
  std::vector<int> waiting(static_cast<std::size_t>(n), 0);  // operands not yet placed
  for (int i = 0; i < n; ++i)
    for (int j : operands_of(code[static_cast<std::size_t>(i)])) {
      users[static_cast<std::size_t>(j)].push_back(i);
      ++waiting[static_cast<std::size_t>(i)];
    }
  std::vector<int> remaining(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) remaining[static_cast<std::size_t>(j)] = static_cast<int>(users[static_cast<std::size_t>(j)].size());
  std::vector<char> is_output(static_cast<std::size_t>(n), 0);
  for (int o : program.outputs) is_output[static_cast<std::size_t>(o)] = 1;

  // Operands whose last unplaced use instruction i is: the registers placing it frees.
  const auto kills = [&](int i) {
    int k = 0;
    for (int j : operands_of(code[static_cast<std::size_t>(i)]))
      k += !is_leaf(code[static_cast<std::size_t>(j)]) && !is_output[static_cast<std::size_t>(j)] &&
           remaining[static_cast<std::size_t>(j)] == 1;
    return k;
  };
  // Largest kills first, then the latest made ready, then the lowest index.
  using Entry = std::tuple<int, int, int>;  // kills, ready stamp, -index
  std::priority_queue<Entry> ready;
  int stamp = 0;
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  std::vector<char> placed(static_cast<std::size_t>(n), 0);
  // Places i; `push` puts the users it makes ready on the queue (the leaves' users are queued
  // together afterwards, so that the source's order breaks their ties).
  const auto place = [&](int i, bool push) {
    placed[static_cast<std::size_t>(i)] = 1;
    order.push_back(i);
    for (int j : operands_of(code[static_cast<std::size_t>(i)])) {
      // The one use left of j now frees it: that user's priority rises, if it is ready.
      if (--remaining[static_cast<std::size_t>(j)] == 1)
        for (int u : users[static_cast<std::size_t>(j)])
          if (!placed[static_cast<std::size_t>(u)] && waiting[static_cast<std::size_t>(u)] == 0)
            ready.emplace(kills(u), ++stamp, -u);
    }
    ++stamp;
    for (int u : users[static_cast<std::size_t>(i)])
      if (--waiting[static_cast<std::size_t>(u)] == 0 && push) ready.emplace(kills(u), stamp, -u);
  };
  for (int i = 0; i < n; ++i)
    if (is_leaf(code[static_cast<std::size_t>(i)])) place(i, false);
  for (int i = 0; i < n; ++i)
    if (!placed[static_cast<std::size_t>(i)] && waiting[static_cast<std::size_t>(i)] == 0)
      ready.emplace(kills(i), 0, -i);
  while (!ready.empty()) {
    const auto [k, s, neg_i] = ready.top();
    ready.pop();
    const int i = -neg_i;
    // A stale entry: placed already, or pushed again since with a higher priority.
    if (placed[static_cast<std::size_t>(i)] || k != kills(i)) continue;
    place(i, true);
  }

  // The program in that order, operands and outputs renumbered.
  std::vector<int> slot(static_cast<std::size_t>(n), -1);
  Program out;
  out.code.reserve(code.size());
  for (int i : order) {
    Instr in = code[static_cast<std::size_t>(i)];
    if (in.a >= 0) in.a = slot[static_cast<std::size_t>(in.a)];
    if (in.b >= 0) in.b = slot[static_cast<std::size_t>(in.b)];
    slot[static_cast<std::size_t>(i)] = static_cast<int>(out.code.size());
    out.code.push_back(in);
  }
  for (int o : program.outputs) out.outputs.push_back(slot[static_cast<std::size_t>(o)]);
  out.output_names = program.output_names;
  return out;
}

int max_live_values(const Program& program) {
  const std::vector<Instr>& code = program.code;
  const std::size_t n = code.size();
  std::vector<std::size_t> last_use(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int j : operands_of(code[i])) last_use[static_cast<std::size_t>(j)] = i;
  for (int o : program.outputs) last_use[static_cast<std::size_t>(o)] = n;
  // ends[i]: values whose last use is instruction i (they die once it has read them).
  std::vector<int> ends(n + 1, 0);
  int live = 0, most = 0;
  for (std::size_t i = 0; i < n; ++i) {
    live -= ends[i];
    if (is_leaf(code[i])) continue;
    ++live;
    most = std::max(live, most);
    if (last_use[i] > i)
      ++ends[last_use[i]];
    else
      --live;  // read by nothing: dead at once
  }
  return most;
}

}  // namespace isotrace::expr
