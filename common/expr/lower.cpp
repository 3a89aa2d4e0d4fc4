// From the DAG to straight-line code. Node ids are already a topological order (a node is
// interned after its operands): the reachable nodes in id order are a program, which is then
// put in an order that needs few registers.
#include <vector>

#include "common/expr/graph.h"

namespace isotrace::expr {

Program lower(const Graph& g, const std::vector<NodeId>& outputs,
              const std::vector<std::string>& output_names) {
  std::vector<char> reached(g.size(), 0);
  std::vector<NodeId> stack(outputs.begin(), outputs.end());
  while (!stack.empty()) {
    const NodeId id = stack.back();
    stack.pop_back();
    if (reached[static_cast<std::size_t>(id)]) continue;
    reached[static_cast<std::size_t>(id)] = 1;
    const Node& n = g.node(id);
    if (n.a >= 0) stack.push_back(n.a);
    if (n.b >= 0) stack.push_back(n.b);
  }

  Program p;
  std::vector<int> slot(g.size(), -1);
  for (std::size_t id = 0; id < g.size(); ++id) {
    if (!reached[id]) continue;
    const Node& n = g.node(static_cast<NodeId>(id));
    Instr in;
    in.op = n.op;
    in.a = n.a >= 0 ? slot[static_cast<std::size_t>(n.a)] : -1;
    in.b = n.b >= 0 ? slot[static_cast<std::size_t>(n.b)] : -1;
    in.value = n.value;
    in.index = n.index;
    slot[id] = static_cast<int>(p.code.size());
    p.code.push_back(in);
  }
  for (NodeId out : outputs) p.outputs.push_back(slot[static_cast<std::size_t>(out)]);
  p.output_names = output_names;
  // Id order computes all of f before its derivatives read it again (schedule.cpp).
  return schedule_for_registers(p);
}

}  // namespace isotrace::expr
