// The expression DAG. Nodes are hash-consed: asking for a node that exists returns the existing
// one, so identical sub-expressions are one node and common-subexpression elimination is
// structural. Every constructor simplifies (constant folding, algebraic identities) before it
// interns, so whatever is built here — including derivatives — is already simplified.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/expr/ast.h"
#include "common/expr/program.h"
#include "common/expr/semantics.h"

namespace isotrace::expr {

using NodeId = int;

struct Node {
  Op op = Op::constant;
  NodeId a = -1;
  NodeId b = -1;
  double value = 0.0;  // Op::constant
  int index = -1;      // Op::input / Op::param
};

class Graph {
 public:
  const Node& node(NodeId id) const { return nodes_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return nodes_.size(); }
  bool is_constant(NodeId id, double v) const;
  bool is_constant(NodeId id) const { return node(id).op == Op::constant; }

  // Leaves.
  NodeId constant(double v);
  NodeId input(Input in);
  NodeId param(int index);

  // Simplifying constructors. apply() dispatches on op and takes operands as the op's arity.
  NodeId apply(Op op, NodeId a, NodeId b = -1);
  NodeId add(NodeId a, NodeId b) { return apply(Op::add, a, b); }
  NodeId sub(NodeId a, NodeId b) { return apply(Op::sub, a, b); }
  NodeId mul(NodeId a, NodeId b) { return apply(Op::mul, a, b); }
  NodeId div(NodeId a, NodeId b) { return apply(Op::div, a, b); }
  NodeId neg(NodeId a) { return apply(Op::neg, a); }

  // Adds the tree to the graph (integer exponents become products here). Each of x, y, z is
  // read as origin[i] + x (an origin of 0 leaves it as it is): the tree in a frame whose
  // origin is `origin`, simplified as it is built.
  NodeId from_ast(const Ast& ast, const std::array<double, 3>& origin = {0.0, 0.0, 0.0});

 private:
  NodeId intern(const Node& n);
  NodeId make(Op op, NodeId a, NodeId b = -1);  // interns without simplifying
  bool constant_led(NodeId id) const;           // c * x: a constant factor that may move outward
  bool negative_multiple(NodeId id) const;  // c * x with c < 0: a - c*x reads better as a + |c|*x
  NodeId simplify_add(NodeId a, NodeId b);
  NodeId simplify_sub(NodeId a, NodeId b);
  NodeId simplify_mul(NodeId a, NodeId b);
  NodeId simplify_div(NodeId a, NodeId b);
  NodeId simplify_neg(NodeId a);
  NodeId simplify_pow(NodeId a, NodeId b);
  NodeId integer_power(NodeId a, long n);
  NodeId power_product(NodeId a, NodeId b);  // a * b in a power's expansion: no reassociation

  struct KeyHash {
    std::size_t operator()(const Node& n) const;
  };
  struct KeyEq {
    bool operator()(const Node& x, const Node& y) const;
  };
  std::vector<Node> nodes_;
  std::unordered_map<Node, NodeId, KeyHash, KeyEq> interned_;
};

// d(root)/d(wrt) for wrt in {x, y, z}, built (and so simplified) in the same graph.
NodeId derivative(Graph& g, NodeId root, Input wrt);

// Straight-line code for the given roots: the nodes they reach, in topological order.
Program lower(const Graph& g, const std::vector<NodeId>& outputs,
              const std::vector<std::string>& output_names);

// Infix text of a node, in the expression language (parses back to an equal value).
std::string print_node(const Graph& g, NodeId id, const std::vector<std::string>& params);

}  // namespace isotrace::expr
