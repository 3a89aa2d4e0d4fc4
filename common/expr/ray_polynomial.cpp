// Expansion of f(o + t d) in powers of t, node by node over the DAG: a node becomes the list of
// its coefficients (nodes of the same graph, so shared sub-expressions stay shared and every
// coefficient is simplified as it is built). Hash-consing creates a node after its operands,
// so visiting the reachable nodes in increasing id is a topological order and needs no stack.
#include "common/expr/ray_polynomial.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "common/expr/text.h"

namespace isotrace::expr {

namespace {

// A polynomial in x, y, z of a few hundred terms expands into a few thousand coefficient
// nodes; a budget far above that keeps a hostile product of sums from growing without bound.
constexpr std::size_t kNodeBudget = 200000;

using Coefficients = std::vector<NodeId>;  // c0, c1, ...; empty: not a polynomial

class Expander {
 public:
  explicit Expander(Graph& g) : g_(g), start_size_(g.size()) {}

  RayPolynomial run(NodeId root) {
    RayPolynomial out;
    std::vector<bool> reached(g_.size(), false);
    std::vector<NodeId> stack{root};
    reached[static_cast<std::size_t>(root)] = true;
    while (!stack.empty()) {
      const Node n = g_.node(stack.back());
      stack.pop_back();
      for (const NodeId operand : {n.a, n.b})
        if (operand >= 0 && !reached[static_cast<std::size_t>(operand)]) {
          reached[static_cast<std::size_t>(operand)] = true;
          stack.push_back(operand);
        }
    }
    const std::size_t last = reached.size();
    for (std::size_t id = 0; id < last; ++id) {
      if (!reached[id]) continue;
      Coefficients c = expand(static_cast<NodeId>(id));
      if (!why_.empty()) {
        out.not_polynomial = why_;
        return out;
      }
      memo_.emplace(static_cast<NodeId>(id), std::move(c));
    }
    Coefficients c = memo_.at(root);
    // A leading coefficient that simplified to zero (x*x - x*x) lowers the degree.
    while (c.size() > 1 && g_.is_constant(c.back(), 0.0)) c.pop_back();
    out.degree = static_cast<int>(c.size()) - 1;
    std::vector<std::string> names;
    for (int i = 0; i <= out.degree; ++i) names.push_back(cat({"c", std::to_string(i)}));
    out.coefficients = lower(g_, c, names);
    return out;
  }

 private:
  const Coefficients& of(NodeId id) const { return memo_.at(id); }
  int degree(NodeId id) const { return static_cast<int>(of(id).size()) - 1; }
  NodeId coefficient(const Coefficients& c, std::size_t i) {
    return i < c.size() ? c[i] : g_.constant(0.0);
  }
  Coefficients fail(std::string why) {
    why_ = std::move(why);
    return {};
  }
  bool over_budget() { return g_.size() - start_size_ > kNodeBudget; }

  Coefficients expand(NodeId id) {
    const Node n = g_.node(id);
    switch (n.op) {
      case Op::constant:
      case Op::param:
        return {id};
      case Op::input: {
        const Input in = static_cast<Input>(n.index);
        if (in == Input::x) return {id, g_.input(Input::dx)};
        if (in == Input::y) return {id, g_.input(Input::dy)};
        if (in == Input::z) return {id, g_.input(Input::dz)};
        return {id};
      }
      case Op::add:
      case Op::sub: {
        const Coefficients &a = of(n.a), &b = of(n.b);
        Coefficients c(std::max(a.size(), b.size()));
        for (std::size_t i = 0; i < c.size(); ++i)
          c[i] = g_.apply(n.op, coefficient(a, i), coefficient(b, i));
        return c;
      }
      case Op::neg: {
        Coefficients c = of(n.a);
        for (NodeId& v : c) v = g_.neg(v);
        return c;
      }
      case Op::mul: {
        const Coefficients &a = of(n.a), &b = of(n.b);
        const int deg = degree(n.a) + degree(n.b);
        if (deg > kMaxRayDegree)
          return fail(cat(
              {"degree ", std::to_string(deg), " in t, above ", std::to_string(kMaxRayDegree)}));
        Coefficients c(static_cast<std::size_t>(deg) + 1, -1);
        for (std::size_t i = 0; i < a.size(); ++i)
          for (std::size_t j = 0; j < b.size(); ++j) {
            const NodeId term = g_.mul(a[i], b[j]);
            NodeId& sum = c[i + j];
            sum = sum < 0 ? term : g_.add(sum, term);
          }
        if (over_budget()) return fail("an expansion in t too large to generate");
        return c;
      }
      case Op::div:
        if (degree(n.b) == 0) {
          Coefficients c = of(n.a);
          for (NodeId& v : c) v = g_.div(v, n.b);
          return c;
        }
        return fail("a division by an expression in x, y, z");
      default: {
        // Any other operation of constants and parameters alone is a constant along the ray;
        // of x, y, z it is not a polynomial (an integer power was a product by now).
        const bool constant = (n.a < 0 || degree(n.a) == 0) && (n.b < 0 || degree(n.b) == 0);
        if (constant) return {id};
        return fail(cat({std::string(op_info(n.op).name), " of x, y, z"}));
      }
    }
  }

  Graph& g_;
  const std::size_t start_size_;
  std::unordered_map<NodeId, Coefficients> memo_;
  std::string why_;
};

}  // namespace

RayPolynomial ray_polynomial(Graph& g, NodeId root) {
  return Expander(g).run(root);
}

}  // namespace isotrace::expr
