// Infix text of DAG nodes for `isotrace check` and generated-code comments. Shared nodes are
// written out at each use (the SSA listing shows the sharing), so the text is capped: a deep
// derivative could otherwise print exponentially long.
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "common/expr/graph.h"

namespace isotrace::expr {

namespace {

constexpr std::size_t kMaxChars = 4000;

enum Precedence { kSum = 1, kProduct = 2, kUnary = 3, kPower = 4, kAtom = 5 };

class NodePrinter {
 public:
  NodePrinter(const Graph& g, const std::vector<std::string>& params) : g_(g), params_(params) {}

  std::string run(NodeId root) {
    // An explicit stack of pieces to write, pushed in reverse so that they pop in reading
    // order: a flat chain of N terms is N levels deep, more than the call stack could take.
    stack_.push_back({root, {}});
    while (!stack_.empty() && out_.size() <= kMaxChars) {
      const Piece piece = stack_.back();
      stack_.pop_back();
      if (piece.id < 0)
        out_ += piece.text;
      else
        print(piece.id);
    }
    if (out_.size() > kMaxChars) {
      out_.resize(kMaxChars);
      out_ += " ...";
    }
    return out_;
  }

 private:
  // A node to print bare (its caller decided the brackets), or literal text when id < 0.
  struct Piece {
    NodeId id = -1;
    std::string_view text;
  };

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

  void text(std::string_view t) { stack_.push_back({-1, t}); }
  void child(NodeId id, int min_precedence) {
    const bool parens = precedence(id) < min_precedence;
    if (parens) text(")");
    stack_.push_back({id, {}});
    if (parens) text("(");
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

  // Writes what comes before the node's first operand and pushes the rest, last piece first.
  void print(NodeId id) {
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
      text("^2");
      child(n.a, kAtom);
      return;
    }
    const bool infix = n.op == Op::add || n.op == Op::sub || n.op == Op::mul || n.op == Op::div;
    if (infix) {
      const int p = precedence(id);
      child(n.b, precedence(n.b) == kUnary ? kAtom : p + 1);
      if (p == kSum)
        text(n.op == Op::add ? " + " : " - ");
      else
        text(op_info(n.op).spelling);
      child(n.a, p);
      return;
    }
    if (n.op == Op::pow) {
      child(n.b, kUnary);
      text("^");
      child(n.a, kAtom);
      return;
    }
    out_ += op_info(n.op).spelling;
    out_ += '(';
    text(")");
    if (n.b >= 0) {
      stack_.push_back({n.b, {}});
      text(", ");
    }
    stack_.push_back({n.a, {}});
  }

  const Graph& g_;
  const std::vector<std::string>& params_;
  std::string out_;
  std::vector<Piece> stack_;
};

}  // namespace

std::string print_node(const Graph& g, NodeId id, const std::vector<std::string>& params) {
  return NodePrinter(g, params).run(id);
}

}  // namespace isotrace::expr
