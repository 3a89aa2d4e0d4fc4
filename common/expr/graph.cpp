// Interning of nodes and the translation of parse trees into the DAG.
#include "common/expr/graph.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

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

NodeId Graph::from_ast(const Ast& root, const std::array<double, 3>& origin) {
  // Post-order with an explicit stack: a node is built once its operands are, and operands
  // are visited first to last, so node ids come out as a recursive walk would number them.
  struct Visit {
    const Ast* ast;
    bool operands_done;
  };
  std::vector<Visit> todo{{&root, false}};
  std::vector<NodeId> built;  // ids of finished subtrees, operands of the next node on top
  while (!todo.empty()) {
    const Visit v = todo.back();
    todo.pop_back();
    const Ast& ast = *v.ast;
    switch (ast.op) {
      case Op::constant:
        built.push_back(constant(ast.value));
        continue;
      case Op::input: {
        const NodeId in = input(static_cast<Input>(ast.index));
        const bool shifted = ast.index < 3 && origin[static_cast<std::size_t>(ast.index)] != 0.0;
        built.push_back(shifted ? add(constant(origin[static_cast<std::size_t>(ast.index)]), in)
                                : in);
        continue;
      }
      case Op::param:
        built.push_back(param(ast.index));
        continue;
      default:
        break;
    }
    const std::size_t arity = ast.args.size();
    if (arity < 1 || arity > 2)
      throw std::logic_error("from_ast: an operation node with " + std::to_string(arity) +
                             " operands");
    if (!v.operands_done) {
      todo.push_back({&ast, true});
      for (std::size_t i = arity; i-- > 0;) todo.push_back({ast.args[i].get(), false});
      continue;
    }
    const NodeId b = arity > 1 ? built.back() : -1;
    if (arity > 1) built.pop_back();
    const NodeId a = built.back();
    built.pop_back();
    built.push_back(apply(ast.op, a, b));
  }
  return built.back();
}

NodeId Graph::make(Op op, NodeId a, NodeId b) {
  Node n;
  n.op = op;
  n.a = a;
  n.b = b;
  return intern(n);
}

}  // namespace isotrace::expr
