// Expression text -> parser -> printer -> simplifier (the DAG) -> lowered program. Checked:
// errors point inside the text; print_ast's text parses back to the same tree; the lowered
// program is well formed; and the simplified program computes what the tree says, wherever
// the tree's own arithmetic stays finite and well conditioned (the simplifier's one promise,
// common/expr/simplify.cpp).
#include <cmath>
#include <limits>
#include <vector>

#include "common/expr/ast.h"
#include "common/expr/graph.h"
#include "common/expr/semantics.h"
#include "tests/fuzz/fuzz_support.h"

namespace isotrace::expr {
namespace {

const std::vector<std::string> kParams = {"R", "r", "a"};

struct Point {
  double in[kInputCount];
  double params[3];
};
const Point kPoints[] = {{{0.37, -1.21, 0.83, 0, 0, 1}, {1.3, 0.45, -0.7}},
                         {{1.7, 0.29, -0.64, 0, 1, 0}, {0.8, 2.25, 3.1}}};

// What rounding may change in a value: `error` bounds, to first order, how far any evaluation
// that rounds differently from the tree (folded constants, reassociated sums, x^201 expanded
// into multiplications) can land from the tree's value, propagated through each operation's
// derivative. Where that bound stops being small against the operand (an argument of tan known
// only to 1e30, a divisor known to less than its own size, floor or sign at their jump), no
// evaluation order is more right than another and the two values are not compared.
struct Value {
  double value;
  double error;
  // The largest and smallest magnitudes a reordering of the product this value heads can meet
  // on its way: the product of its factors' magnitudes clamped below (reach) or above (low) at
  // 1. The simplifier moves a product's constant factors outward (0.001*((1e308 + z^2)*r) for
  // 1*(1e308 + z^2 - 1)*0.001*r), which is exact in the reals and only rounds differently in
  // doubles, unless a partial product overflows or underflows: past reach > DBL_MAX or
  // 0 < low < DBL_MIN the order decides the value and the two evaluations are not compared.
  double reach = 1.0;
  double low = 1.0;
};

// reach and low of a value that heads no product: its own magnitude, clamped at 1.
void own_magnitude(Value& v) {
  v.reach = std::max(1.0, std::fabs(v.value));
  v.low = std::min(1.0, std::fabs(v.value));
}
constexpr double kUnit = 0x1p-53;  // the unit roundoff of double
constexpr double kSmall = 1e-3;    // the largest relative operand error first order trusts

// The error of n = op(a, b) from the operands' errors, plus the rounding of n itself; NaN where
// the result is not determined by the operands to within rounding.
double propagate(Op op, const Value& a, const Value& b, double n) {
  const double ea = a.error, eb = b.error, va = std::fabs(a.value), vb = std::fabs(b.value);
  const bool exact = ea == 0.0 && eb == 0.0;
  double rounding = 8 * kUnit * std::fabs(n);  // libm's transcendentals and one reordering
  double e = NAN;
  switch (op) {
    case Op::add:
    case Op::sub:
      e = ea + eb;
      break;
    case Op::mul:
      e = vb * ea + va * eb + ea * eb;
      break;
    case Op::div:
      if (eb <= kSmall * vb) e = (ea + std::fabs(n) * eb) / (vb - eb);
      break;
    case Op::neg:
    case Op::abs:
      e = ea;
      rounding = 0;
      break;
    case Op::min:
    case Op::max:
      e = std::max(ea, eb);
      rounding = 0;
      break;
    case Op::pow: {
      // An integer power may be expanded into |b| multiplications, each rounding once.
      if (b.value == std::round(b.value)) rounding *= 1 + std::min(std::fabs(b.value), 1e6) / 4;
      if (exact) {
        e = 0;
      } else if (a.value > 0 && ea <= kSmall * va) {
        const double relative = vb * ea / (va - ea) + std::fabs(std::log(va)) * eb;
        if (relative <= kSmall) e = std::fabs(n) * std::expm1(relative);
      } else if (a.value < 0 && eb == 0 && ea <= kSmall * va) {
        const double relative = vb * ea / (va - ea);
        if (relative <= kSmall) e = std::fabs(n) * std::expm1(relative);
      }
      break;
    }
    case Op::sin:
    case Op::cos:
      e = std::min(ea, 2.0);
      break;
    case Op::tan:
      if (ea <= kSmall && ea * std::fabs(n) <= kSmall) e = (1 + n * n) * ea * (1 + 4 * kSmall);
      break;
    case Op::asin:
    case Op::acos:
      if (va + ea < 1 && ea <= kSmall * (1 - va)) e = ea / std::sqrt(1 - (va + ea) * (va + ea));
      break;
    case Op::atan:
      e = ea;
      break;
    case Op::atan2: {
      const double r = std::hypot(a.value, b.value);
      const bool cut = b.value < 0 && va <= ea && ea > 0;  // the jump from pi to -pi
      if (!cut && std::max(ea, eb) <= kSmall * r) e = (ea + eb) / (r * (1 - 2 * kSmall));
      break;
    }
    case Op::exp:
      e = std::fabs(n) * std::expm1(ea);
      break;
    case Op::log:
      if (ea <= kSmall * va) e = ea / (va - ea);
      break;
    case Op::sqrt:
      if (ea == 0 || a.value - ea >= 0)
        e = ea == 0 ? 0 : std::min(ea / std::sqrt(va), std::sqrt(ea));
      break;
    case Op::floor:
      if (std::floor(a.value - ea) == std::floor(a.value + ea)) e = 0;
      rounding = 0;
      break;
    case Op::sign:
      if (ea == 0 || ea < va) e = 0;
      rounding = 0;
      break;
    case Op::constant:
    case Op::input:
    case Op::param:
      e = 0;
      break;
  }
  return e + rounding;
}

// The tree's value as written (no simplification), its error bound, and the largest magnitude
// met on the way; NaN when any step leaves the finite numbers, when rounding alone could change
// the result beyond first order (propagate), or when a step underflows: a product, quotient,
// power or exponential of non-zero operands that comes out zero or subnormal. Past an
// underflow the order of operations decides the result (x^-21610 taken as 1/x^21610 is inf
// where pow gives 0), and the simplifier promises its values only up to rounding. Likewise NaN
// when a reordering of a product could leave the doubles (Value::reach and low).
Value eval_tree(const Ast& root, const Point& p, double& magnitude) {
  struct Visit {
    const Ast* n;
    bool done;
  };
  std::vector<Visit> todo{{&root, false}};
  std::vector<Value> values;
  bool finite = true;
  while (!todo.empty()) {
    const Visit v = todo.back();
    todo.pop_back();
    const Ast& n = *v.n;
    Value value{0.0, 0.0};
    if (n.op == Op::constant || n.op == Op::input || n.op == Op::param) {
      value.value = n.op == Op::constant ? n.value
                    : n.op == Op::input  ? p.in[n.index]
                                         : p.params[n.index];
      own_magnitude(value);
    } else if (!v.done) {
      todo.push_back({&n, true});
      for (std::size_t i = n.args.size(); i-- > 0;) todo.push_back({n.args[i].get(), false});
      continue;
    } else {
      const Value b = n.args.size() > 1 ? values.back() : Value{0.0, 0.0};
      if (n.args.size() > 1) values.pop_back();
      const Value a = values.back();
      values.pop_back();
      value.value = apply_op<double>(n.op, a.value, b.value);
      value.error = propagate(n.op, a, b, value.value);
      if (n.op == Op::mul) {
        value.reach = a.reach * b.reach;
        value.low = a.low * b.low;
      } else if (n.op == Op::div) {
        value.reach = a.reach / b.low;
        value.low = a.low / b.reach;
      } else if (n.op == Op::neg) {
        value.reach = a.reach;
        value.low = a.low;
      } else {
        own_magnitude(value);
      }
      if (!(value.reach <= std::numeric_limits<double>::max()) ||
          (value.low > 0 && value.low < std::numeric_limits<double>::min()))
        finite = false;
      const bool scales = n.op == Op::mul || n.op == Op::div || n.op == Op::pow || n.op == Op::exp;
      if (scales && std::fabs(value.value) < std::numeric_limits<double>::min() && a.value != 0.0 &&
          (n.op != Op::mul || b.value != 0.0))
        finite = false;
    }
    finite = finite && std::isfinite(value.value) && std::isfinite(value.error);
    if (std::isfinite(value.value)) magnitude = std::max(magnitude, std::fabs(value.value));
    values.push_back(value);
  }
  return finite ? values.back() : Value{NAN, NAN};
}

void check_program(const Program& p) {
  for (std::size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    const int arity = op_info(in.op).arity;
    if ((arity >= 1 && (in.a < 0 || std::size_t(in.a) >= i)) ||
        (arity == 2 && (in.b < 0 || std::size_t(in.b) >= i)) || (arity < 2 && in.b >= 0))
      fuzz::finding("lowered instruction " + std::to_string(i) + " reads a later value");
    if (in.op == Op::param && (in.index < 0 || std::size_t(in.index) >= kParams.size()))
      fuzz::finding("lowered program reads a parameter that does not exist");
  }
  for (int out : p.outputs)
    if (out < 0 || std::size_t(out) >= p.code.size()) fuzz::finding("output outside the program");
}

}  // namespace
}  // namespace isotrace::expr

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isotrace;
  using namespace isotrace::expr;
  const std::string_view text = fuzz::as_text(data, size);
  const std::string file = "fuzz.toml";
  std::unique_ptr<Ast> ast;
  try {
    ast = parse(text, kParams, SourceLocation{file, 1, 1});
  } catch (const Error& e) {
    fuzz::check_location(e, text, file);
    return 0;
  }

  const std::string printed = print_ast(*ast, kParams);
  try {
    if (!same_tree(*ast, *parse(printed, kParams)))
      fuzz::finding("print_ast text parses to another tree: " + printed);
  } catch (const Error& e) {
    fuzz::finding("print_ast text does not parse: " + printed + "\n" + e.format());
  }

  Graph g;
  const NodeId f = g.from_ast(*ast);
  const Program program = lower(g, {f}, {"f"});
  check_program(program);
  (void)print_node(g, f, kParams);

  Evaluator<double> evaluator(program);
  for (const Point& p : kPoints) {
    double magnitude = 0.0;
    const Value tree = eval_tree(*ast, p, magnitude);
    const double expected = tree.value;
    if (!std::isfinite(expected)) continue;
    double got = 0.0;
    evaluator.run(p.in, p.params, &got);
    for (double v : evaluator.values())
      if (std::isfinite(v)) magnitude = std::max(magnitude, std::fabs(v));
    // Folding constants and expanding integer powers round differently from the tree; the
    // error is relative to the largest value met, as cancellation makes a small result carry
    // the error of large terms, or the tree's own error bound where an operation amplifies it.
    const double tolerance = std::max(1e-9 * std::max(1.0, magnitude), 4 * tree.error);
    if (!(std::fabs(got - expected) <= tolerance))
      fuzz::finding("simplified value " + std::to_string(got) + " differs from the tree's " +
                    std::to_string(expected) + " for: " + printed);
  }
  return 0;
}
