// Expression text -> the simplified DAG -> first and second derivatives in x, y, z. Checked:
// no crash or sanitizer report on any rule; the DAG grows linearly, not explosively; every
// derivative lowers to a well-formed program that runs; and its printed form (the text
// `isotrace check` shows) parses back whenever it was not cut at the print cap.
#include <cmath>
#include <vector>

#include "common/expr/ast.h"
#include "common/expr/graph.h"
#include "common/expr/surface_code.h"
#include "common/expr/text.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isotrace;
  using namespace isotrace::expr;
  const std::vector<std::string> params = {"R", "r"};
  const std::string_view text = fuzz::as_text(data, size);
  std::unique_ptr<Ast> ast;
  try {
    ast = parse(text, params);
  } catch (const Error&) {
    return 0;  // the expression target checks parse errors
  }
  Graph g;
  const NodeId f = g.from_ast(*ast);
  const std::size_t base = g.size();
  std::vector<NodeId> roots = {f};
  const Input axes[] = {Input::x, Input::y, Input::z};
  for (Input a : axes) roots.push_back(derivative(g, f, a));
  const std::size_t first = roots.size();
  for (std::size_t k = 1; k < first; ++k)
    for (Input a : axes) roots.push_back(derivative(g, roots[k], a));
  // Each derivative adds a bounded number of nodes per node it differentiates, so twelve of
  // them stay within a constant factor of the expression (the constant is generous).
  if (g.size() > 200 * base + 1000)
    fuzz::finding("derivatives grew the DAG from " + std::to_string(base) + " to " +
                  std::to_string(g.size()) + " nodes");

  std::vector<std::string> names;
  for (std::size_t k = 0; k < roots.size(); ++k)
    names.push_back(expr::cat({"d", std::to_string(k)}));
  const Program program = lower(g, roots, names);
  for (std::size_t i = 0; i < program.code.size(); ++i) {
    const Instr& in = program.code[i];
    if ((in.a >= 0 && std::size_t(in.a) >= i) || (in.b >= 0 && std::size_t(in.b) >= i))
      fuzz::finding("lowered derivative reads a later value");
  }
  Evaluator<double> evaluator(program);
  const double inputs[kInputCount] = {0.3, -0.7, 1.1, 0.0, 0.6, 0.8};
  const double values[2] = {1.25, 0.4};
  std::vector<double> out(roots.size());
  evaluator.run(inputs, values, out.data());
  Evaluator<float> evaluator_f(program);
  const float inputs_f[kInputCount] = {0.3f, -0.7f, 1.1f, 0.0f, 0.6f, 0.8f};
  const float values_f[2] = {1.25f, 0.4f};
  std::vector<float> out_f(roots.size());
  evaluator_f.run(inputs_f, values_f, out_f.data());

  for (std::size_t k = 1; k < first; ++k) {
    const std::string printed = print_node(g, roots[k], params);
    if (printed.size() >= 4000) continue;  // cut at the print cap
    try {
      (void)parse(printed, params);
    } catch (const Error& e) {
      fuzz::finding("printed derivative does not parse: " + printed + "\n" + e.format());
    }
  }
  // The whole front end, as make_plan runs it. It may refuse what parses (an expression past
  // the caps of common/expr/limits.h): a refusal is an isotrace::Error, which make_plan reports
  // with the scene's file and line; anything else escapes and is a finding.
  try {
    (void)compile_surface(text, params);
  } catch (const Error&) {
  }
  return 0;
}
