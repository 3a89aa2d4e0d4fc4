// Expression text -> parser -> printer -> simplifier (the DAG) -> lowered program. Checked:
// errors point inside the text; print_ast's text parses back to the same tree; the lowered
// program is well formed; and the simplified program computes what the tree says, wherever
// the tree's own arithmetic stays finite (the simplifier's one promise, common/expr/simplify.cpp).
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

// The tree's value as written (no simplification), and the largest magnitude met on the way;
// NaN when any step leaves the finite numbers, or underflows: a product, quotient, power or
// exponential of non-zero operands that comes out zero or subnormal. Past an underflow the
// order of operations decides the result (x^-21610 taken as 1/x^21610 is inf where pow gives
// 0), and the simplifier promises its values only up to rounding, which assumes neither.
double eval_tree(const Ast& root, const Point& p, double& magnitude) {
  struct Visit {
    const Ast* n;
    bool done;
  };
  std::vector<Visit> todo{{&root, false}};
  std::vector<double> values;
  bool finite = true;
  while (!todo.empty()) {
    const Visit v = todo.back();
    todo.pop_back();
    const Ast& n = *v.n;
    double value = 0;
    if (n.op == Op::constant) {
      value = n.value;
    } else if (n.op == Op::input) {
      value = p.in[n.index];
    } else if (n.op == Op::param) {
      value = p.params[n.index];
    } else if (!v.done) {
      todo.push_back({&n, true});
      for (std::size_t i = n.args.size(); i-- > 0;) todo.push_back({n.args[i].get(), false});
      continue;
    } else {
      const double b = n.args.size() > 1 ? values.back() : 0.0;
      if (n.args.size() > 1) values.pop_back();
      const double a = values.back();
      values.pop_back();
      value = apply_op<double>(n.op, a, b);
      const bool scales = n.op == Op::mul || n.op == Op::div || n.op == Op::pow || n.op == Op::exp;
      if (scales && std::fabs(value) < std::numeric_limits<double>::min() && a != 0.0 &&
          (n.op != Op::mul || b != 0.0))
        finite = false;
    }
    finite = finite && std::isfinite(value);
    if (std::isfinite(value)) magnitude = std::max(magnitude, std::fabs(value));
    values.push_back(value);
  }
  return finite ? values.back() : NAN;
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
    const double expected = eval_tree(*ast, p, magnitude);
    if (!std::isfinite(expected)) continue;
    double got = 0.0;
    evaluator.run(p.in, p.params, &got);
    for (double v : evaluator.values())
      if (std::isfinite(v)) magnitude = std::max(magnitude, std::fabs(v));
    // Folding constants and expanding integer powers round differently from the tree; the
    // error is relative to the largest value met, as cancellation makes a small result carry
    // the error of large terms.
    if (!(std::fabs(got - expected) <= 1e-9 * std::max(1.0, magnitude)))
      fuzz::finding("simplified value " + std::to_string(got) + " differs from the tree's " +
                    std::to_string(expected) + " for: " + printed);
  }
  return 0;
}
