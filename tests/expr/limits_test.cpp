// The expression caps (common/expr/limits.h) and the promise behind them: no pass after the
// parser recurses over the input, so a flat chain at the node cap runs through every stage on a
// stack far smaller than the default, and only real nesting meets the depth bound.
#include <gtest/gtest.h>

#include <pthread.h>

#include <chrono>
#include <functional>

#include "common/codegen/emit.h"
#include "common/expr/ast.h"
#include "common/expr/graph.h"
#include "common/expr/limits.h"
#include "common/expr/print.h"
#include "common/expr/surface_code.h"

namespace isotrace::expr {
namespace {

const std::vector<std::string> kParams = {"R"};

std::string error_of(const std::string& text) {
  try {
    compile_surface(text, kParams);
  } catch (const Error& e) {
    return e.message();
  }
  ADD_FAILURE() << "no error for an expression of " << text.size() << " bytes";
  return {};
}

// "t0 + t1 + ... ": `terms` copies of `term` joined by " + " (or `op`).
std::string chain(const std::string& term, int terms, const std::string& op = "+") {
  std::string out = term;
  out.reserve(std::size_t(terms) * (term.size() + op.size()));
  for (int i = 1; i < terms; ++i) out += op + term;
  return out;
}

// Runs `body` on a thread whose stack is `bytes` large: a pass that recursed once per term of a
// chain at the node cap would overflow it (and the test would crash, not fail quietly).
void on_small_stack(std::size_t bytes, const std::function<void()>& body) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, bytes), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

// A tenth of what even the smallest frame per term of a chain at the node cap would need
// (ten thousand levels of 48 bytes or more). Sanitizers make every frame larger, so their
// builds get more.
#if defined(__SANITIZE_ADDRESS__)  // GCC
#define ISOTRACE_TEST_ASAN 1
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer)
#define ISOTRACE_TEST_ASAN 1
#endif
#endif
#if defined(ISOTRACE_TEST_ASAN)
constexpr std::size_t kSmallStack = 1024 * 1024;
#else
constexpr std::size_t kSmallStack = 128 * 1024;
#endif

TEST(ExpressionLimits, AFlatSumAtTheNodeCapCompilesPrintsAndEmitsWithoutRecursion) {
  // kMaxExpressionNodes / 2 terms give kMaxExpressionNodes - 1 nodes: x, and "+ x" per term.
  const std::string text = chain("x", kMaxExpressionNodes / 2);
  on_small_stack(kSmallStack, [&] {
    const std::unique_ptr<Ast> ast = parse(text, kParams);
    const std::string printed = print_ast(*ast, kParams);
    EXPECT_EQ(printed, chain("x", kMaxExpressionNodes / 2, " + "));
    EXPECT_TRUE(same_tree(*ast, *parse(printed, kParams)));
    const SurfaceCode code = compile_surface(text, kParams);
    // The simplified text is cut at the print cap; the derivative folds to the term count.
    EXPECT_EQ(code.simplified.substr(code.simplified.size() - 4), " ...");
    EXPECT_EQ(code.df_dx, format_number(kMaxExpressionNodes / 2));
    const std::string glsl = codegen::emit_surface_functions(code, 0, codegen::glsl_dialect(),
                                                             kParams, /*with_dfdt=*/true);
    EXPECT_GT(glsl.size(), std::size_t(kMaxExpressionNodes) * 10);
    EXPECT_FALSE(print_program(code.f, kParams).empty());
  });
}

TEST(ExpressionLimits, AFlatProductOfDistinctTermsDifferentiatesWithoutRecursion) {
  // A product chain is the deepest derivative: each factor's rule reads the whole left part.
  std::string text = "x";
  for (int i = 1; text.size() < 40000; ++i) text += "*(y+" + std::to_string(i) + ")";
  on_small_stack(kSmallStack, [&] {
    const SurfaceCode code = compile_surface(text, kParams);
    EXPECT_GT(code.grad.code.size(), 10000u);
    EXPECT_FALSE(code.df_dy.empty());
  });
}

TEST(ExpressionLimits, AChainOfConstantsThatCannotFoldIsNeitherWalkedNorDoubledBySquaring) {
  // 1e300 * 1e300 is beyond double, so x*1e300*1e300*... keeps every constant: a chain of 5000
  // that the product with y must not recurse along.
  const std::string product = "(x" + chain("", 5001, "*1e300") + ")*y";
  on_small_stack(kSmallStack, [&] {
    EXPECT_FALSE(compile_surface(product, kParams).simplified.empty());
    // The expression fuzz target's input: squaring such a chain 14 times doubled it each time.
    const SurfaceCode code =
        compile_surface("(8888888889(888888888800419326z+0)^21065-0+0)^-25610", kParams);
    EXPECT_LT(code.f.code.size(), 200u);
  });
}

TEST(ExpressionLimits, AOneMegabyteFlatSumIsRefusedByTheNodeCapNotAsNestedTooDeeply) {
  const std::string text = chain("x", 500000);  // 999999 bytes, as in the report that crashed
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(text);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(message.find("nested"), std::string::npos) << message.substr(0, 200);
  EXPECT_NE(message.find("expression too large: more than " + std::to_string(kMaxExpressionNodes) +
                         " operations and operands"),
            std::string::npos)
      << message.substr(0, 200);
  EXPECT_LT(seconds, 2.0) << "the cap must be met before the expensive work";
  // The message shows a window of the line around the column, not the megabyte.
  EXPECT_LT(message.size(), 400u);
}

TEST(ExpressionLimits, AFlatSumOfDistinctTermsIsNotCalledNestedTooDeeply) {
  std::string text;
  for (int i = 0; text.size() < 1000000; ++i) text += "sin(x*" + std::to_string(i) + ")+";
  text += "1";
  const std::string message = error_of(text);
  EXPECT_EQ(message.find("nested"), std::string::npos) << message.substr(0, 200);
  EXPECT_NE(message.find("expression too large"), std::string::npos) << message.substr(0, 200);
  // Below the cap the same shape is an ordinary expression.
  std::string fine;
  for (int i = 0; i < 2000; ++i) fine += "abs(x*" + std::to_string(i) + ")+";
  fine += "1";
  EXPECT_NO_THROW(compile_surface(fine, kParams));
}

TEST(ExpressionLimits, TextLongerThanTheCapIsRefusedBeforeItIsRead) {
  const std::string text(kMaxExpressionBytes + 1, ' ');
  const std::string message = error_of(text);
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "expression too long: " + std::to_string(kMaxExpressionBytes + 1) + " bytes (at most " +
                std::to_string(kMaxExpressionBytes) + " are supported)");
}

TEST(ExpressionLimits, NestingUpToTheBoundParsesAndBeyondItIsRefusedWithTheBound) {
  const int n = kMaxExpressionDepth;
  const std::string deepest =
      std::string(std::size_t(n), '(') + "x" + std::string(std::size_t(n), ')');
  EXPECT_NO_THROW(compile_surface(deepest, kParams));
  const std::string expected = "expression nested too deeply: more than " + std::to_string(n) +
                               " levels of brackets, call arguments, signs or exponents";
  const std::string brackets = "(" + deepest + ")";
  EXPECT_EQ(error_of(brackets).substr(0, expected.size()), expected);
  EXPECT_EQ(error_of(std::string(std::size_t(n) + 1, '-') + "x").substr(0, expected.size()),
            expected);
  EXPECT_EQ(error_of(chain("x", n + 2, "^")).substr(0, expected.size()), expected);
  std::string calls = "x";
  for (int i = 0; i <= n; ++i) calls = "sin(" + calls + ")";
  EXPECT_EQ(error_of(calls).substr(0, expected.size()), expected);
}

TEST(ExpressionLimits, AnErrorFarIntoALongLineShowsAWindowWithTheCaretUnderTheColumn) {
  const std::string text = chain("x", 3000) + " + q";
  try {
    compile_surface(text, kParams, {"s.toml", 2, 5});
    FAIL() << "accepted";
  } catch (const Error& e) {
    const std::string& m = e.message();
    const std::size_t first = m.find('\n'), second = m.find('\n', first + 1);
    ASSERT_NE(second, std::string::npos);
    const std::string line = m.substr(first + 3, second - first - 3);
    const std::string caret = m.substr(second + 3);
    EXPECT_EQ(line.substr(0, 3), "...");
    EXPECT_LE(line.size(), 130u);
    EXPECT_EQ(line[caret.size() - 1], 'q');
    EXPECT_EQ(e.where().column, 5 + int(text.size()) - 1);
  }
}

// Transcendental operations are what the CUDA compiler pays for (common/expr/limits.h), so
// they are counted over the three programs once they exist, after sharing: sin(x) in f and
// cos(x) in its derivative are two, and the cap is met before any code is emitted.
TEST(ExpressionLimits, TranscendentalOperationsBeyondTheCapAreRefusedWithTheCap) {
  auto sines = [](int terms) {
    std::string out = "0";
    for (int i = 1; i <= terms; ++i) out += " + sin(" + std::to_string(i) + "*x)";
    return out;
  };
  // Each term: sin in f, sin and cos in f with df/dt, cos in the gradient.
  const SurfaceCode ok = compile_surface(sines(kMaxTranscendentalOps / 4), kParams);
  EXPECT_EQ(ok.f.op_counts().transcendental + ok.f_dfdt.op_counts().transcendental +
                ok.grad.op_counts().transcendental,
            kMaxTranscendentalOps);
  const std::string message = error_of(sines(kMaxTranscendentalOps / 4 + 1));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "expression too costly to compile: f, df/dt and the gradient need " +
                std::to_string(kMaxTranscendentalOps + 4) +
                " transcendental operations (sin, cos, exp, log, pow, ...) together, at most " +
                std::to_string(kMaxTranscendentalOps) + " are supported");
  // A shared sub-expression counts once per program, however often it is written.
  EXPECT_NO_THROW(compile_surface(chain("sin(x)", 1000), kParams));
}

// "Did you mean" compares names by edit distance, quadratic in their lengths: an unknown name
// and a parameter name of 300000 characters each would have cost 9e10 steps. Long names get
// no suggestion, and the error comes at once.
TEST(ExpressionLimits, AnUnknownLongNameIsRefusedAtOnceWithoutASuggestion) {
  const std::vector<std::string> params = {std::string(300000, 'p') + "1"};
  const std::string text = std::string(300000, 'p') + "2 + x";
  const auto start = std::chrono::steady_clock::now();
  try {
    compile_surface(text, params);
    FAIL() << "accepted";
  } catch (const Error& e) {
    const std::string first_line = e.message().substr(0, e.message().find('\n'));
    EXPECT_EQ(first_line.substr(0, 14), "unknown name '");
    EXPECT_EQ(first_line.find("did you mean"), std::string::npos);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  // Short names still get their suggestion.
  EXPECT_NE(error_of("x + Rr").find("(did you mean 'R'?)"), std::string::npos);
}

}  // namespace
}  // namespace isotrace::expr
