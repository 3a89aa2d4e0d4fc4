// Symbolic differentiation on the DAG. Each rule reuses the node being differentiated where
// it can (d exp(u) = exp(u) du, d(a/b) = (da - (a/b) db) / b), so the derivative shares
// work with f and the emitted f_dfdt computes those parts once.
#include <unordered_map>
#include <vector>

#include "common/expr/graph.h"

namespace isotrace::expr {

namespace {

class Differentiator {
 public:
  Differentiator(Graph& g, Input wrt) : g_(g), wrt_(wrt) {}

  // d(root), with every node below it differentiated first, operands before the node that
  // uses them, from an explicit stack: a chain of N terms is N levels deep, far more than the
  // call stack could take.
  NodeId d(NodeId root) {
    std::vector<NodeId> stack{root};
    while (!stack.empty()) {
      const NodeId f = stack.back();
      if (memo_.count(f)) {
        stack.pop_back();
        continue;
      }
      const Node n = g_.node(f);
      bool operands_ready = true;
      if (reads_operand_derivatives(n.op)) {
        // b first, so that a is differentiated first, as a recursive walk would.
        for (const NodeId operand : {n.b, n.a}) {
          if (operand >= 0 && !memo_.count(operand)) {
            stack.push_back(operand);
            operands_ready = false;
          }
        }
      }
      if (!operands_ready) continue;
      stack.pop_back();
      memo_.emplace(f, rule(f));
    }
    return memo_.at(root);
  }

 private:
  NodeId c(double v) { return g_.constant(v); }

  // Leaves, floor and sign have a derivative that does not depend on their operands'.
  static bool reads_operand_derivatives(Op op) {
    return op_info(op).arity > 0 && op != Op::floor && op != Op::sign;
  }
  NodeId derived(NodeId operand) const { return memo_.at(operand); }

  NodeId rule(NodeId f) {
    const Node n = g_.node(f);  // a copy: building nodes may grow the graph
    switch (n.op) {
      case Op::constant:
      case Op::param:
        return c(0.0);
      case Op::input:
        return c(n.index == static_cast<int>(wrt_) ? 1.0 : 0.0);
      case Op::floor:
      case Op::sign:
        return c(0.0);  // zero wherever they are differentiable
      default:
        break;
    }
    const NodeId a = n.a, b = n.b;
    const NodeId da = derived(a);
    const NodeId db = op_info(n.op).arity == 2 ? derived(b) : c(0.0);
    switch (n.op) {
      case Op::add:
        return g_.add(da, db);
      case Op::sub:
        return g_.sub(da, db);
      case Op::neg:
        return g_.neg(da);
      case Op::mul:
        return g_.add(g_.mul(da, b), g_.mul(a, db));
      case Op::div:
        return g_.div(g_.sub(da, g_.mul(f, db)), b);
      case Op::pow: {
        if (g_.is_constant(db, 0.0))  // b * a^(b-1) * da, also for a parameter exponent
          return g_.mul(g_.mul(b, g_.apply(Op::pow, a, g_.sub(b, c(1.0)))), da);
        const NodeId log_a = g_.apply(Op::log, a);
        if (g_.is_constant(da, 0.0)) return g_.mul(g_.mul(f, log_a), db);
        return g_.mul(f, g_.add(g_.mul(db, log_a), g_.div(g_.mul(b, da), a)));
      }
      case Op::sin:
        return g_.mul(g_.apply(Op::cos, a), da);
      case Op::cos:
        return g_.neg(g_.mul(g_.apply(Op::sin, a), da));
      case Op::tan:
        return g_.mul(g_.add(c(1.0), g_.mul(f, f)), da);
      case Op::asin:
        return g_.div(da, root_one_minus_square(a));
      case Op::acos:
        return g_.neg(g_.div(da, root_one_minus_square(a)));
      case Op::atan:
        return g_.div(da, g_.add(c(1.0), g_.mul(a, a)));
      case Op::atan2:  // atan2(a, b) = angle of (b, a): (b da - a db) / (a^2 + b^2)
        return g_.div(g_.sub(g_.mul(b, da), g_.mul(a, db)), g_.add(g_.mul(a, a), g_.mul(b, b)));
      case Op::exp:
        return g_.mul(f, da);
      case Op::log:
        return g_.div(da, a);
      case Op::sqrt:
        return g_.div(da, g_.mul(c(2.0), f));
      case Op::abs:
        return g_.mul(g_.apply(Op::sign, a), da);
      case Op::min:
      case Op::max: {
        // min(a,b)' = a' where a < b, b' where a > b, written without a select:
        // ((a'+b') -+ sign(a-b) (a'-b')) / 2. Exact wherever a != b.
        if (da == db) return da;
        const NodeId s = g_.mul(g_.apply(Op::sign, g_.sub(a, b)), g_.sub(da, db));
        const NodeId sum = g_.add(da, db);
        return g_.mul(c(0.5), n.op == Op::min ? g_.sub(sum, s) : g_.add(sum, s));
      }
      default:
        return c(0.0);
    }
  }

  NodeId root_one_minus_square(NodeId a) {
    return g_.apply(Op::sqrt, g_.sub(c(1.0), g_.mul(a, a)));
  }

  Graph& g_;
  Input wrt_;
  std::unordered_map<NodeId, NodeId> memo_;
};

}  // namespace

NodeId derivative(Graph& g, NodeId root, Input wrt) {
  return Differentiator(g, wrt).d(root);
}

}  // namespace isotrace::expr
