// Infix text of DAG nodes for `isotrace check` and generated-code comments. Shared nodes are
// written out at each use (the SSA listing shows the sharing), so the text is capped: a deep
// derivative could otherwise print exponentially long.
#include <cmath>
#include <string>

#include "common/expr/graph.h"

namespace isotrace::expr {

namespace {

constexpr std::size_t kMaxChars = 4000;

enum Precedence { kSum = 1, kProduct = 2, kUnary = 3, kPower = 4, kAtom = 5 };

class NodePrinter {
 public:
  NodePrinter(const Graph& g, const std::vector<std::string>& params) : g_(g), params_(params) {}

  std::string run(NodeId id) {
    print(id);
    if (out_.size() > kMaxChars) {
      out_.resize(kMaxChars);
      out_ += " ...";
    }
    return out_;
  }

 private:
  bool is_square(const Node& n) const { return n.op == Op::mul && n.a == n.b; }

  int precedence(NodeId id) const {
    const Node& n = g_.node(id);
    switch (n.op) {
      case Op::constant:
        return n.value < 0 || std::signbit(n.value) ? kUnary : kAtom;
      case Op::add:
      case Op::sub:
        return kSum;
      case Op::mul:
        return is_square(n) ? kPower : kProduct;
      case Op::div:
        return kProduct;
      case Op::neg:
        return kUnary;
      case Op::pow:
        return kPower;
      default:
        return kAtom;
    }
  }

  void child(NodeId id, int min_precedence) {
    const bool parens = precedence(id) < min_precedence;
    if (parens) out_ += '(';
    print(id);
    if (parens) out_ += ')';
  }

  void constant(double v) {
    // inf and nan are not numbers of the language; these forms parse back to them.
    if (std::isnan(v))
      out_ += "(0/0)";
    else if (std::isinf(v))
      out_ += v > 0 ? "(1/0)" : "(-1/0)";
    else
      out_ += format_number(v);
  }

  void print(NodeId id) {
    if (out_.size() > kMaxChars) return;
    const Node& n = g_.node(id);
    switch (n.op) {
      case Op::constant:
        constant(n.value);
        return;
      case Op::input:
        out_ += input_name(static_cast<Input>(n.index));
        return;
      case Op::param:
        out_ += params_.at(static_cast<std::size_t>(n.index));
        return;
      case Op::neg:
        out_ += '-';
        child(n.a, kUnary);
        return;
      default:
        break;
    }
    if (is_square(n)) {  // x*x reads as x^2 (and parses back to the same node)
      child(n.a, kAtom);
      out_ += "^2";
      return;
    }
    const bool infix = n.op == Op::add || n.op == Op::sub || n.op == Op::mul || n.op == Op::div;
    if (infix) {
      const int p = precedence(id);
      child(n.a, p);
      out_ += p == kSum ? " " : "";
      out_ += op_info(n.op).spelling;
      out_ += p == kSum ? " " : "";
      child(n.b, precedence(n.b) == kUnary ? kAtom : p + 1);
      return;
    }
    if (n.op == Op::pow) {
      child(n.a, kAtom);
      out_ += '^';
      child(n.b, kUnary);
      return;
    }
    out_ += op_info(n.op).spelling;
    out_ += '(';
    print(n.a);
    if (n.b >= 0) {
      out_ += ", ";
      print(n.b);
    }
    out_ += ')';
  }

  const Graph& g_;
  const std::vector<std::string>& params_;
  std::string out_;
};

}  // namespace

std::string print_node(const Graph& g, NodeId id, const std::vector<std::string>& params) {
  return NodePrinter(g, params).run(id);
}

}  // namespace isotrace::expr
