// Constant folding and algebraic identities, applied as each node is built. Every rule keeps
// the value (up to rounding when constants are combined), except x*0 -> 0 and x/x -> 1, which
// differ only where x is infinite, NaN or zero: places a marcher cannot use anyway.
// Nodes are copied, not referenced, below: building a node may grow the node vector.
#include <cmath>
#include <limits>
#include <utility>

#include "common/expr/graph.h"

namespace isotrace::expr {

namespace {

bool commutative(Op op) {
  return op == Op::add || op == Op::mul || op == Op::min || op == Op::max;
}

// Largest integer exponent expanded into multiplications (by squaring, so at most ~34 of them).
constexpr double kMaxExpandedExponent = 65536.0;

// Whether two constants that the expression applies one after the other may be combined into
// one: only when the combined constant is as representable as the steps it replaces. 2 * (1e308
// * x) is 2e308 * x = inf * x folded, but a finite 2e308-ish product of x and the constants
// where x is small; and 1e-200 * (1e-200 * x) would fold to 0 * x, then to 0. Such a rule then
// keeps the constants apart (found by the expression fuzz target, docs/fuzzing.md).
bool sum_foldable(double sum) {
  return std::isfinite(sum);
}
bool product_foldable(double c1, double c2) {
  const double p = c1 * c2;
  if (!std::isfinite(p)) return false;
  if (c1 == 0.0 || c2 == 0.0) return true;
  return std::fabs(p) >= std::numeric_limits<double>::min();  // no underflow to 0 or subnormal
}

}  // namespace

bool Graph::constant_led(NodeId id) const {
  const Node& n = node(id);
  return n.op == Op::mul && is_constant(n.a);
}

bool Graph::negative_multiple(NodeId id) const {
  const Node& n = node(id);
  return n.op == Op::mul && is_constant(n.a) && node(n.a).value < 0.0;
}

NodeId Graph::apply(Op op, NodeId a, NodeId b) {
  const bool binary = op_info(op).arity == 2;
  if (is_constant(a) && (!binary || is_constant(b)))
    return constant(apply_op<double>(op, node(a).value, binary ? node(b).value : 0.0));
  // One order for commutative operands, constant first, so that a+b and b+a are one node and
  // the rules below only look for constants on the left.
  if (commutative(op) && (is_constant(b) || (!is_constant(a) && b < a))) std::swap(a, b);
  switch (op) {
    case Op::add:
      return simplify_add(a, b);
    case Op::sub:
      return simplify_sub(a, b);
    case Op::mul:
      return simplify_mul(a, b);
    case Op::div:
      return simplify_div(a, b);
    case Op::neg:
      return simplify_neg(a);
    case Op::pow:
      return simplify_pow(a, b);
    case Op::abs:
      if (node(a).op == Op::neg) return apply(Op::abs, node(a).a);
      if (node(a).op == Op::abs) return a;
      return make(op, a);
    case Op::min:
    case Op::max:
      if (a == b) return a;
      return make(op, a, b);
    case Op::floor:
    case Op::sign:
      if (node(a).op == op) return a;  // floor and sign are idempotent
      return make(op, a);
    default:
      return make(op, a, b);
  }
}

NodeId Graph::simplify_add(NodeId a, NodeId b) {
  if (is_constant(a, 0.0)) return b;
  const Node na = node(a);
  const Node nb = node(b);
  if (nb.op == Op::neg) return sub(a, nb.a);
  if (na.op == Op::neg) return sub(b, na.a);
  if (a == b) return mul(constant(2.0), a);  // exact: x + x == 2 * x
  if (negative_multiple(b)) return sub(a, mul(constant(-node(nb.a).value), nb.b));
  if (negative_multiple(a)) return sub(b, mul(constant(-node(na.a).value), na.b));
  if (na.op == Op::constant && (nb.op == Op::add || nb.op == Op::sub) && is_constant(nb.a) &&
      sum_foldable(na.value + node(nb.a).value)) {
    const NodeId c = constant(na.value + node(nb.a).value);  // c1 + (c2 +- x)
    return apply(nb.op, c, nb.b);
  }
  return make(Op::add, a, b);
}

NodeId Graph::simplify_sub(NodeId a, NodeId b) {
  if (is_constant(b, 0.0)) return a;
  if (is_constant(a, 0.0)) return neg(b);
  if (a == b) return constant(0.0);
  const Node na = node(a);
  const Node nb = node(b);
  if (nb.op == Op::neg) return add(a, nb.a);
  if (negative_multiple(b)) return add(a, mul(constant(-node(nb.a).value), nb.b));
  if (na.op == Op::neg) return neg(add(na.a, b));
  if (nb.op == Op::constant && (na.op == Op::add || na.op == Op::sub) && is_constant(na.a) &&
      sum_foldable(node(na.a).value - nb.value))
    return apply(na.op, constant(node(na.a).value - nb.value), na.b);  // (c1 +- x) - c2
  const bool fold_c1_c2 = na.op == Op::constant && (nb.op == Op::sub || nb.op == Op::add) &&
                          is_constant(nb.a) && sum_foldable(na.value - node(nb.a).value);
  if (fold_c1_c2 && nb.op == Op::sub)  // c1 - (c2 - x)
    return add(constant(na.value - node(nb.a).value), nb.b);
  if (fold_c1_c2 && nb.op == Op::add)  // c1 - (c2 + x)
    return sub(constant(na.value - node(nb.a).value), nb.b);
  return make(Op::sub, a, b);
}

NodeId Graph::simplify_mul(NodeId a, NodeId b) {
  const Node na = node(a);
  const Node nb = node(b);
  if (na.op == Op::constant) {
    if (na.value == 0.0) return a;
    if (na.value == 1.0) return b;
    if (na.value == -1.0) return neg(b);
    if ((nb.op == Op::mul || nb.op == Op::div) && is_constant(nb.a) &&
        product_foldable(na.value, node(nb.a).value))  // c1 * (c2 * x), c1 * (c2 / x)
      return apply(nb.op, constant(na.value * node(nb.a).value), nb.b);
    if (nb.op == Op::neg) return mul(constant(-na.value), nb.a);
    return make(Op::mul, a, b);
  }
  if (na.op == Op::neg && nb.op == Op::neg) return mul(na.a, nb.a);
  if (na.op == Op::neg) return neg(mul(na.a, b));
  if (nb.op == Op::neg) return neg(mul(a, nb.a));
  // Constant factors move outward, where they meet and fold: 2*(u*(2*x)) -> 4*(u*x). A chain
  // of constants that could not fold (c1*(c2*x) with c1*c2 beyond double) moves no further:
  // moving it would recurse once per constant in it, and squaring such a chain doubles it, so
  // (8888888889*(8.9e17*z))^21065 grew chains of thousands and overflowed the stack (found by
  // the expression fuzz target, docs/fuzzing.md).
  if (nb.op == Op::mul && is_constant(nb.a) && !constant_led(nb.b)) return mul(nb.a, mul(a, nb.b));
  if (na.op == Op::mul && is_constant(na.a) && !constant_led(na.b)) return mul(na.a, mul(na.b, b));
  return make(Op::mul, a, b);
}

NodeId Graph::simplify_div(NodeId a, NodeId b) {
  const Node na = node(a);
  const Node nb = node(b);
  if (is_constant(b, 1.0)) return a;
  if (is_constant(b, -1.0)) return neg(a);
  if (is_constant(a, 0.0)) return a;
  if (a == b) return constant(1.0);
  if (nb.op == Op::constant) {
    int exponent = 0;
    // Dividing by a power of two is exactly multiplying by its inverse, and a multiply is
    // several times cheaper than a divide on a GPU.
    const double mantissa = std::fabs(std::frexp(nb.value, &exponent));
    if (mantissa == 0.5 && std::isfinite(1.0 / nb.value)) return mul(constant(1.0 / nb.value), a);
  }
  if (na.op == Op::neg && nb.op == Op::neg) return div(na.a, nb.a);
  if (na.op == Op::neg) return neg(div(na.a, b));
  if (nb.op == Op::neg) return neg(div(a, nb.a));
  return make(Op::div, a, b);
}

NodeId Graph::simplify_neg(NodeId a) {
  const Node na = node(a);
  if (na.op == Op::neg) return na.a;
  if (na.op == Op::sub) return sub(na.b, na.a);
  if ((na.op == Op::mul || na.op == Op::div) && is_constant(na.a))
    return apply(na.op, constant(-node(na.a).value), na.b);
  return make(Op::neg, a);
}

NodeId Graph::simplify_pow(NodeId a, NodeId b) {
  if (is_constant(a, 1.0)) return a;
  const Node nb = node(b);
  if (nb.op == Op::constant) {
    const double n = nb.value;
    // Integer powers become products: exact for negative bases, where GLSL's pow is undefined.
    if (n == std::floor(n) && std::fabs(n) <= kMaxExpandedExponent)
      return integer_power(a, static_cast<long>(n));
    if (n == 0.5) return apply(Op::sqrt, a);
  }
  return make(Op::pow, a, b);
}

// Squaring multiplies the base's nodes as they are: no constant moves out of the base. Moving
// them would compute c^n * u^n for (c*u)^n, and u^n overflows where the power does not:
// (0.58*x)^2106 at x = 1.7 is 1.3e-13, but x^2106 is inf there (found by the expression fuzz
// target, docs/fuzzing.md). Only the sign moves out, which is exact.
NodeId Graph::integer_power(NodeId a, long n) {
  if (n == 0) return constant(1.0);
  if (n < 0) return div(constant(1.0), integer_power(a, -n));
  if (n == 1) return a;
  if (node(a).op == Op::neg) {
    const NodeId magnitude = integer_power(node(a).a, n);
    return n % 2 == 1 ? neg(magnitude) : magnitude;
  }
  if (n % 2 == 1) return power_product(integer_power(a, n - 1), a);
  const NodeId half = integer_power(a, n / 2);
  return power_product(half, half);
}

NodeId Graph::power_product(NodeId a, NodeId b) {
  if (is_constant(a) && is_constant(b)) return apply(Op::mul, a, b);
  // The order apply gives commutative operands, so that u*v and v*u are one node.
  if (is_constant(b) || (!is_constant(a) && b < a)) std::swap(a, b);
  return make(Op::mul, a, b);
}

}  // namespace isotrace::expr
