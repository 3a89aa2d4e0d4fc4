// The order of a program's instructions, chosen so that few values are live at once.
//
// Node ids are interned in the order the graph was built: all of f, then each derivative. A
// program of several outputs printed in that order computes every sub-expression of f before
// the derivative needs it again, so each one stays live across the rest of f: blobby-75's
// f_dfdt held its 75 exponentials at once, and ptxas gave the kernel 255 registers and 8 warps
// of 64 (docs/cuda-kernel.md "Instruction order"). No compiler in the chain reorders a straight
// line of this length for register pressure (NVVM keeps the order; ptxas schedules for latency
// within it), so the program comes in an order that needs few registers.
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
std::vector<std::size_t> operands_of(const Instr& in) {
  std::vector<std::size_t> ops;
  if (in.a >= 0) ops.push_back(std::size_t(in.a));
  if (in.b >= 0 && in.b != in.a) ops.push_back(std::size_t(in.b));
  return ops;
}

}  // namespace

Program schedule_for_registers(const Program& program) {
  const std::vector<Instr>& code = program.code;
  const std::size_t n = code.size();
  // users[j]: the instructions that read j (each once); remaining[j]: how many of them are not
  // placed yet; waiting[i]: how many of i's operands are not placed yet.
  std::vector<std::vector<std::size_t>> users(n);
  std::vector<int> waiting(n, 0), remaining(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : operands_of(code[i])) {
      users[j].push_back(i);
      ++waiting[i];
      ++remaining[j];
    }
  std::vector<char> is_output(n, 0), placed(n, 0);
  for (int o : program.outputs) is_output[std::size_t(o)] = 1;

  // Operands whose last unplaced reader instruction i is: the registers placing it frees.
  const auto kills = [&](std::size_t i) {
    int k = 0;
    for (std::size_t j : operands_of(code[i]))
      k += !is_leaf(code[j]) && !is_output[j] && remaining[j] == 1;
    return k;
  };
  // Largest kills first, then the latest made ready, then the lowest index.
  using Entry = std::tuple<int, int, long>;  // kills, ready stamp, -index
  std::priority_queue<Entry> ready;
  const auto enqueue = [&](std::size_t i, int stamp) { ready.emplace(kills(i), stamp, -long(i)); };
  int stamp = 0;
  std::vector<std::size_t> order;
  order.reserve(n);
  // Places i; `push` queues the users it makes ready (the leaves' users are queued together
  // afterwards, so that the source's order breaks their ties).
  const auto place = [&](std::size_t i, bool push) {
    placed[i] = 1;
    order.push_back(i);
    for (std::size_t j : operands_of(code[i])) {
      // The one reader left of j now frees it: that reader's priority rises, if it is ready.
      if (--remaining[j] == 1)
        for (std::size_t u : users[j])
          if (!placed[u] && waiting[u] == 0) enqueue(u, ++stamp);
    }
    ++stamp;
    for (std::size_t u : users[i])
      if (--waiting[u] == 0 && push) enqueue(u, stamp);
  };
  for (std::size_t i = 0; i < n; ++i)
    if (is_leaf(code[i])) place(i, false);
  for (std::size_t i = 0; i < n; ++i)
    if (!placed[i] && waiting[i] == 0) enqueue(i, 0);
  while (!ready.empty()) {
    const auto [k, s, neg_i] = ready.top();
    ready.pop();
    const std::size_t i = std::size_t(-neg_i);
    // A stale entry: placed already, or queued again since with a higher priority.
    if (placed[i] || k != kills(i)) continue;
    place(i, true);
  }

  // The program in that order, operands and outputs renumbered.
  std::vector<int> slot(n, -1);
  Program out;
  out.code.reserve(n);
  for (std::size_t i : order) {
    Instr in = code[i];
    if (in.a >= 0) in.a = slot[std::size_t(in.a)];
    if (in.b >= 0) in.b = slot[std::size_t(in.b)];
    slot[i] = int(out.code.size());
    out.code.push_back(in);
  }
  for (int o : program.outputs) out.outputs.push_back(slot[std::size_t(o)]);
  out.output_names = program.output_names;
  return out;
}

int max_live_values(const Program& program) {
  const std::vector<Instr>& code = program.code;
  const std::size_t n = code.size();
  std::vector<std::size_t> last_use(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : operands_of(code[i])) last_use[j] = i;
  for (int o : program.outputs) last_use[std::size_t(o)] = n;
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
