// Printing and comparing parse trees.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/expr/ast.h"

namespace isotrace::expr {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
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

void print(const Ast& n, const std::vector<std::string>& params, std::string& out);

void print_child(const Ast& child, int min_precedence, const std::vector<std::string>& params,
                 std::string& out) {
  const bool parens = precedence(child) < min_precedence;
  if (parens) out += '(';
  print(child, params, out);
  if (parens) out += ')';
}

void print(const Ast& n, const std::vector<std::string>& params, std::string& out) {
  switch (n.op) {
    case Op::constant:
      out += format_number(n.value);
      return;
    case Op::input:
      out += input_name(static_cast<Input>(n.index));
      return;
    case Op::param:
      out += params.at(static_cast<std::size_t>(n.index));
      return;
    case Op::neg:
      out += '-';
      print_child(*n.args[0], kUnary, params, out);
      return;
    default:
      break;
  }
  if (is_infix(n.op) && n.args.size() == 2) {
    const int p = precedence(n);
    const std::string_view symbol = n.op == Op::pow ? "^" : op_info(n.op).spelling;
    // Left-associative operators keep a same-level left child bare; ^ is right-associative
    // and its exponent may be a unary minus (x^-2).
    const int left_min = n.op == Op::pow ? kAtom : p;
    const int right_min = n.op == Op::pow ? kUnary : p + 1;
    print_child(*n.args[0], left_min, params, out);
    out += p == kSum ? " " : "";
    out += symbol;
    out += p == kSum ? " " : "";
    // A negated right operand reads better bracketed: a*(-b), a - (-b).
    print_child(*n.args[1], n.args[1]->op == Op::neg && n.op != Op::pow ? kAtom : right_min, params,
                out);
    return;
  }
  out += op_info(n.op).spelling;
  out += '(';
  for (std::size_t i = 0; i < n.args.size(); ++i) {
    if (i) out += ", ";
    print(*n.args[i], params, out);
  }
  out += ')';
}

}  // namespace

std::string print_ast(const Ast& node, const std::vector<std::string>& params) {
  std::string out;
  print(node, params, out);
  return out;
}

bool same_tree(const Ast& a, const Ast& b) {
  if (a.op != b.op || a.args.size() != b.args.size()) return false;
  if (a.op == Op::constant && a.value != b.value) return false;
  if ((a.op == Op::input || a.op == Op::param) && a.index != b.index) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!same_tree(*a.args[i], *b.args[i])) return false;
  return true;
}

}  // namespace isotrace::expr
