// Printing and comparing parse trees.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "common/expr/ast.h"
#include "common/text/number_text.h"

namespace isotrace::expr {

std::string format_number(double v) {
  return number_text(v);
}

namespace {

// Binding strength, loosest first. A child is parenthesised when it binds more loosely than
// its position allows.
enum Precedence { kSum = 1, kProduct = 2, kUnary = 3, kPower = 4, kAtom = 5 };

int precedence(const Ast& n) {
  switch (n.op) {
    case Op::add:
    case Op::sub:
      return kSum;
    case Op::mul:
    case Op::div:
      return kProduct;
    case Op::neg:
      return kUnary;
    case Op::pow:
      return n.args.empty() ? kAtom : kPower;
    default:
      return kAtom;
  }
}

bool is_infix(Op op) {
  return op == Op::add || op == Op::sub || op == Op::mul || op == Op::div || op == Op::pow;
}

// The printer walks the tree with an explicit stack of pieces to write: a piece is either a
// node (printed bare; its caller decided the brackets) or literal text. Pieces are pushed in
// reverse so that they pop in reading order.
struct Piece {
  const Ast* node = nullptr;
  std::string_view text;
};

void push_child(std::vector<Piece>& stack, const Ast& child, int min_precedence) {
  const bool parens = precedence(child) < min_precedence;
  if (parens) stack.push_back({nullptr, ")"});
  stack.push_back({&child, {}});
  if (parens) stack.push_back({nullptr, "("});
}

void print(const Ast& root, const std::vector<std::string>& params, std::string& out) {
  std::vector<Piece> stack{{&root, {}}};
  while (!stack.empty()) {
    const Piece piece = stack.back();
    stack.pop_back();
    if (!piece.node) {
      out += piece.text;
      continue;
    }
    const Ast& n = *piece.node;
    switch (n.op) {
      case Op::constant:
        out += format_number(n.value);
        continue;
      case Op::input:
        out += input_name(static_cast<Input>(n.index));
        continue;
      case Op::param:
        out += params.at(static_cast<std::size_t>(n.index));
        continue;
      case Op::neg:
        out += '-';
        push_child(stack, *n.args[0], kUnary);
        continue;
      default:
        break;
    }
    if (is_infix(n.op) && n.args.size() == 2) {
      const int p = precedence(n);
      // Left-associative operators keep a same-level left child bare; ^ is right-associative
      // and its exponent may be a unary minus (x^-2). A negated right operand reads better
      // bracketed: a*(-b), a - (-b).
      const int left_min = n.op == Op::pow ? kAtom : p;
      const int right_min = n.op == Op::pow ? kUnary : n.args[1]->op == Op::neg ? kAtom : p + 1;
      push_child(stack, *n.args[1], right_min);
      if (p == kSum)
        stack.push_back({nullptr, n.op == Op::add ? " + " : " - "});
      else
        stack.push_back({nullptr, n.op == Op::pow ? "^" : op_info(n.op).spelling});
      push_child(stack, *n.args[0], left_min);
      continue;
    }
    out += op_info(n.op).spelling;
    out += '(';
    stack.push_back({nullptr, ")"});
    for (std::size_t i = n.args.size(); i-- > 0;) {
      stack.push_back({n.args[i].get(), {}});
      if (i) stack.push_back({nullptr, ", "});
    }
  }
}

}  // namespace

std::string print_ast(const Ast& node, const std::vector<std::string>& params) {
  std::string out;
  print(node, params, out);
  return out;
}

bool same_tree(const Ast& a_root, const Ast& b_root) {
  std::vector<std::pair<const Ast*, const Ast*>> stack{{&a_root, &b_root}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (a->op != b->op || a->args.size() != b->args.size()) return false;
    if (a->op == Op::constant && a->value != b->value) return false;
    if ((a->op == Op::input || a->op == Op::param) && a->index != b->index) return false;
    for (std::size_t i = 0; i < a->args.size(); ++i)
      stack.push_back({a->args[i].get(), b->args[i].get()});
  }
  return true;
}

Ast::~Ast() {
  std::vector<std::unique_ptr<Ast>> pending = std::move(args);
  while (!pending.empty()) {
    std::unique_ptr<Ast> n = std::move(pending.back());
    pending.pop_back();
    for (auto& a : n->args) pending.push_back(std::move(a));
    n->args.clear();  // n now dies with no children, so its destructor does not recurse
  }
}

}  // namespace isotrace::expr
