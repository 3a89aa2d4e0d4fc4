// Helpers shared by the expression tests: a reference evaluator that reads the parse tree
// directly (no simplification, no lowering), random points, and random expressions.
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/expr/ast.h"
#include "common/expr/program.h"
#include "common/expr/semantics.h"
#include "common/expr/surface_code.h"

namespace isotrace::expr::test {

// The tree's value as written: every node evaluated in double, pow kept as std::pow.
inline double eval_ast(const Ast& n, const double* inputs, const double* params) {
  switch (n.op) {
    case Op::constant:
      return n.value;
    case Op::input:
      return inputs[n.index];
    case Op::param:
      return params[n.index];
    default:
      break;
  }
  const double a = eval_ast(*n.args[0], inputs, params);
  const double b = n.args.size() > 1 ? eval_ast(*n.args[1], inputs, params) : 0.0;
  return apply_op<double>(n.op, a, b);
}

// Runs a program in double and returns output k.
inline double run_double(const Program& p, const double* inputs, const double* params,
                         std::size_t k = 0) {
  Evaluator<double> e(p);
  std::vector<double> out(p.outputs.size());
  e.run(inputs, params, out.data());
  return out.at(k);
}

// The largest magnitude of any intermediate value: the scale that rounding errors are
// relative to (a difference of two large terms can be small, its error is not).
inline double magnitude(const Program& p, const double* inputs, const double* params) {
  Evaluator<double> e(p);
  std::vector<double> out(p.outputs.size());
  e.run(inputs, params, out.data());
  double m = 0.0;
  for (double v : e.values())
    if (std::isfinite(v)) m = std::max(m, std::fabs(v));
  return m;
}

struct Point {
  double in[kInputCount];
};

// Points with x y z in [lo, hi] and a unit direction.
inline std::vector<Point> random_points(int n, unsigned seed, double lo = -1.5, double hi = 1.5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi), s(-1.0, 1.0);
  std::vector<Point> pts(n);
  for (Point& p : pts) {
    for (int i = 0; i < 3; ++i) p.in[i] = u(rng);
    double d[3] = {s(rng), s(rng), s(rng)};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 1e-12;
    for (int i = 0; i < 3; ++i) p.in[3 + i] = d[i] / len;
  }
  return pts;
}

// A random expression over x y z and the parameters a, b, using every operation, with
// sharing-prone shapes (repeated sub-terms, small integer exponents, constants to fold).
class RandomExpression {
 public:
  explicit RandomExpression(unsigned seed) : rng_(seed) {}

  std::string make(int depth) {
    if (depth == 0 || pick(4) == 0) return leaf();
    const std::string a = make(depth - 1);
    switch (pick(16)) {
      case 0:
        return "(" + a + " + " + make(depth - 1) + ")";
      case 1:
        return "(" + a + " - " + make(depth - 1) + ")";
      case 2:
        return "(" + a + " * " + make(depth - 1) + ")";
      case 3:
        return "(" + a + ") / (2 + " + a + "^2)";  // denominator >= 2
      case 4:
        return "-(" + a + ")";
      case 5:
        return "(" + a + ")^" + std::to_string(pick(5) - 1);  // -1 .. 3
      case 6:
        return "(" + a + " + " + a + ")";  // shared sub-tree
      case 7:
        return "(" + a + " - " + a + " + " + leaf() + ")";  // cancels exactly
      case 8:
        return "(" + a + " * 1 + 0 * " + leaf() + ")";
      case 9:
        return "sin(" + a + ")";
      case 10:
        return "cos(" + a + ") * 2 * (3 * " + leaf() + ")";
      case 11:
        return "atan(" + a + ")";
      case 12:
        return "exp(-(" + a + ")^2)";
      case 13:
        return "sqrt(1 + (" + a + ")^2)";
      case 14:
        return "min(" + a + ", " + make(depth - 1) + ")";
      default:
        return "abs(" + a + ") + atan2(" + a + ", 1 + " + leaf() + "^2)";
    }
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string leaf() {
    static const char* kLeaves[] = {"x", "y", "z", "a", "b", "1", "2", "0.5", "3"};
    return kLeaves[pick(9)];
  }
  std::mt19937 rng_;
};

}  // namespace isotrace::expr::test
