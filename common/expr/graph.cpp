// Interning of nodes and the translation of parse trees into the DAG.
#include "common/expr/graph.h"

#include <cstdint>
#include <cstring>

namespace isotrace::expr {

namespace {

// Constants are keyed by their bits so that NaN finds itself.
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

std::size_t Graph::KeyHash::operator()(const Node& n) const {
  std::size_t h = static_cast<std::size_t>(n.op);
  for (std::uint64_t part :
       {static_cast<std::uint64_t>(static_cast<std::uint32_t>(n.a)),
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(n.b)),
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(n.index)), bits(n.value)})
    h = (h ^ static_cast<std::size_t>(part)) * 0x100000001b3ull + (h >> 29);
  return h;
}

bool Graph::KeyEq::operator()(const Node& x, const Node& y) const {
  return x.op == y.op && x.a == y.a && x.b == y.b && x.index == y.index &&
         bits(x.value) == bits(y.value);
}

NodeId Graph::intern(const Node& n) {
  auto [it, inserted] = interned_.try_emplace(n, static_cast<NodeId>(nodes_.size()));
  if (inserted) nodes_.push_back(n);
  return it->second;
}

bool Graph::is_constant(NodeId id, double v) const {
  const Node& n = node(id);
  return n.op == Op::constant && n.value == v;
}

NodeId Graph::constant(double v) {
  Node n;
  n.op = Op::constant;
  // -0 and 0 are one constant: they compare equal, and "-0" only clutters derivatives.
  n.value = v == 0.0 ? 0.0 : v;
  return intern(n);
}

NodeId Graph::input(Input in) {
  Node n;
  n.op = Op::input;
  n.index = static_cast<int>(in);
  return intern(n);
}

NodeId Graph::param(int index) {
  Node n;
  n.op = Op::param;
  n.index = index;
  return intern(n);
}

NodeId Graph::from_ast(const Ast& ast) {
  switch (ast.op) {
    case Op::constant:
      return constant(ast.value);
    case Op::input:
      return input(static_cast<Input>(ast.index));
    case Op::param:
      return param(ast.index);
    default:
      break;
  }
  const NodeId a = from_ast(*ast.args.at(0));
  const NodeId b = ast.args.size() > 1 ? from_ast(*ast.args[1]) : -1;
  return apply(ast.op, a, b);
}

NodeId Graph::make(Op op, NodeId a, NodeId b) {
  Node n;
  n.op = op;
  n.a = a;
  n.b = b;
  return intern(n);
}

}  // namespace isotrace::expr
