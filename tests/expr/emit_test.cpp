// The generated source in both dialects.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>

#include "common/codegen/emit.h"
#include "common/codegen/program_data.h"
#include "common/expr/surface_code.h"

namespace isotrace::codegen {
namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const std::vector<std::string> kParams = {"R", "r"};

TEST(CodegenEmit, GlslSurfaceFunctionsHaveStableSignatures) {
  const auto sc = expr::compile_surface("R*x*y + sin(z)", kParams);
  const std::string src = emit_surface_functions(sc, 2, glsl_dialect(), kParams, true);
  EXPECT_TRUE(contains(src, "float f_2(vec3 p) {\n")) << src;
  EXPECT_TRUE(contains(src, "float f_dfdt_2(vec3 p, vec3 d, out float df_dt) {\n")) << src;
  EXPECT_TRUE(contains(src, "vec3 grad_f_2(vec3 p) {\n")) << src;
  EXPECT_TRUE(contains(src, " = sin(p.z);\n")) << src;
  EXPECT_TRUE(contains(src, " = cos(p.z);\n")) << src;
  EXPECT_TRUE(contains(src, "params.p_R * p.x;\n")) << src;
  EXPECT_TRUE(contains(src, "  df_dt = v")) << src;
  EXPECT_TRUE(contains(src, "  return vec3(")) << src;
  EXPECT_TRUE(contains(src, "// Surface 2: f = R*x*y + sin(z)\n")) << src;
}

TEST(CodegenEmit, CudaSurfaceFunctionsUseFloatFunctionsAndTheParamsRecord) {
  const auto sc = expr::compile_surface("R*x*y + sin(z) + abs(x)", kParams);
  const std::string src = emit_surface_functions(sc, 0, cuda_dialect(), kParams, true);
  EXPECT_TRUE(contains(src, "__device__ inline float f_0(Vec3f p) {\n"));
  EXPECT_TRUE(
      contains(src, "__device__ inline float f_dfdt_0(Vec3f p, Vec3f d, float& df_dt) {\n"));
  EXPECT_TRUE(contains(src, "__device__ inline Vec3f grad_f_0(Vec3f p) {\n"));
  // The elementary functions through the core's overloads, which take float for a float
  // (common/march/core_math.h; kernel_ptx tests that no double instruction is left).
  EXPECT_TRUE(contains(src, " = isotrace::core::core_sin(p.z);\n")) << src;
  EXPECT_TRUE(contains(src, " = fabsf(p.x);\n")) << src;
  EXPECT_TRUE(contains(src, "params.p_R * p.x;\n")) << src;
  EXPECT_TRUE(contains(src, "(p.x > 0.0f ? 1.0f : (p.x < 0.0f ? -1.0f : 0.0f))")) << src;  // sign
  EXPECT_TRUE(contains(src, "  return Vec3f{")) << src;
  EXPECT_FALSE(contains(src, "= sin(")) << "double-precision call in CUDA code:\n" << src;
}

TEST(CodegenEmit, NoDfDtCodeWhenNotRequested) {
  const auto sc = expr::compile_surface("x^2 + y^2 + z^2 - 1", kParams);
  for (const Dialect* d : {&glsl_dialect(), &cuda_dialect()}) {
    const std::string src = emit_surface_functions(sc, 0, *d, kParams, false);
    EXPECT_FALSE(contains(src, "df_dt")) << src;
    EXPECT_FALSE(contains(src, "f_dfdt")) << src;
    EXPECT_FALSE(contains(src, "d.x")) << src;
  }
}

// The value names ("v12") in a line of generated code.
std::vector<std::string> value_names(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool starts =
        text[i] == 'v' &&
        (i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_'));
    if (!starts) continue;
    std::size_t j = i + 1;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    const bool ends =
        j == text.size() || !(std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_');
    if (j > i + 1 && ends) names.push_back(text.substr(i, j - i));
    i = j;
  }
  return names;
}

// Every statement defines a new name and reads only names defined above it.
void expect_well_formed(const std::string& src) {
  const std::string prefix = "  float ";
  std::set<std::string> defined;
  std::istringstream lines(src);
  std::string line;
  int statements = 0;
  while (std::getline(lines, line)) {
    if (line.find(" {") != std::string::npos && line.back() == '{')
      defined.clear();  // new function
    // A sine and cosine of one value (codegen/emit.cpp): "  float vA, vB;" declares both, the
    // call on the next line defines them from what it reads.
    if (line.rfind("  sincos", 0) == 0 || line.rfind("  isotrace::core::core_sincos(", 0) == 0) {
      ASSERT_EQ(line.back(), ';') << line;
      // The value read may be an input or a parameter (no name), the last two are written.
      const std::vector<std::string> names = value_names(line);
      ASSERT_GE(names.size(), 2u) << line;
      if (names.size() == 3) {
        EXPECT_TRUE(defined.count(names[0])) << names[0] << " used before it is defined: " << line;
      }
      for (std::size_t k = names.size() - 2; k < names.size(); ++k)
        EXPECT_TRUE(defined.insert(names[k]).second) << "defined twice: " << line;
      statements += 2;
      continue;
    }
    if (line.rfind(prefix, 0) != 0) continue;
    if (line.find(" = ") == std::string::npos && line.find(", ") != std::string::npos) continue;
    const std::size_t eq = line.find(" = ");
    ASSERT_NE(eq, std::string::npos) << line;
    ASSERT_EQ(line.back(), ';') << "one statement per line: " << line;
    const std::string name = line.substr(prefix.size(), eq - prefix.size());
    for (const std::string& used : value_names(line.substr(eq + 3)))
      EXPECT_TRUE(defined.count(used)) << used << " used before it is defined: " << line;
    EXPECT_TRUE(defined.insert(name).second) << "defined twice: " << line;
    ++statements;
  }
  EXPECT_GT(statements, 20);
}

TEST(CodegenEmit, EveryFunctionOfTheLanguageIsEmittedWellFormed) {
  const char* text =
      "pow(1 + x^2, y) + sin(x) + cos(y) + tan(z) + asin(0.5*x) + acos(0.5*y) + atan(z) + "
      "atan2(y, x) + exp(x) + log(1 + y^2) + sqrt(1 + z^2) + abs(x) + min(x, y) + max(y, z) + "
      "floor(x) + sign(y) - x/(1 + R^2)";
  const auto sc = expr::compile_surface(text, kParams);
  const std::string glsl = emit_surface_functions(sc, 0, glsl_dialect(), kParams, true);
  const std::string cuda = emit_surface_functions(sc, 0, cuda_dialect(), kParams, true);
  for (const char* fn : {"pow(", "sin(", "cos(", "tan(", "asin(", "acos(", "atan(", "exp(", "log(",
                         "sqrt(", "abs(", "min(", "max(", "floor(", "sign("})
    EXPECT_TRUE(contains(glsl, std::string(" ") + fn)) << fn;
  EXPECT_TRUE(contains(glsl, "atan(p.y, p.x)"));
  for (const char* fn : {"core_pow(", "core_sin(", "core_cos(", "core_tan(", "core_asin(",
                         "core_acos(", "core_atan(", "core_atan2(", "core_exp(", "core_log(",
                         "sqrtf(", "fabsf(", "fminf(", "fmaxf(", "floorf("})
    EXPECT_TRUE(contains(cuda, fn)) << fn;
  expect_well_formed(glsl);
  expect_well_formed(cuda);
}

// sin and cos of one value: one sincos in CUDA (core_sincos: sincosf, one argument reduction,
// where precise sinf and cosf would reduce it twice), two calls in GLSL; counted as a pair by
// op_counts, which the floors read (compare/harness/counted_work.cpp), and named in the cost
// comment.
TEST(CodegenEmit, SinAndCosOfOneValueAreOneSincosInCuda) {
  const auto sc =
      expr::compile_surface("sin(x + z) + R*cos(x + z) + cos(y) + x*y*z + exp(x*y) - y^3", kParams);
  const std::string cuda = emit_surface_functions(sc, 0, cuda_dialect(), kParams, true);
  EXPECT_TRUE(contains(cuda, "  isotrace::core::core_sincos(")) << cuda;
  const std::string f_only = cuda.substr(0, cuda.find("f_dfdt_0"));
  EXPECT_FALSE(contains(f_only, "core_sin(")) << "a sine left alone beside its cosine:\n" << f_only;
  EXPECT_TRUE(contains(cuda, "core_cos(p.y)")) << "cos(y) has no sine to pair with:\n" << cuda;
  EXPECT_TRUE(contains(cuda, "pair(s) of one argument")) << cuda;
  const std::string cuda64 =
      emit_surface_functions(sc, 0, cuda_dialect(Precision::f64), kParams, true);
  EXPECT_TRUE(contains(cuda64, "  isotrace::core::core_sincos(")) << cuda64;
  EXPECT_TRUE(contains(cuda64, "double v")) << cuda64;
  const std::string glsl = emit_surface_functions(sc, 0, glsl_dialect(), kParams, true);
  EXPECT_FALSE(contains(glsl, "sincos(")) << glsl;
  EXPECT_TRUE(contains(glsl, " = sin(")) << glsl;
  EXPECT_EQ(sc.f.op_counts().sincos_pairs, 1);
  EXPECT_EQ(sc.f.op_counts().transcendental, 4);  // the pair still counts as two, with cos(y), exp
  expect_well_formed(cuda);
  expect_well_formed(glsl);
}

TEST(CodegenEmit, LiteralsRoundTripFloatAndAlwaysLookLikeFloats) {
  EXPECT_EQ(format_literal(1.5, glsl_dialect()), "1.5");
  EXPECT_EQ(format_literal(1.5, cuda_dialect()), "1.5f");
  EXPECT_EQ(format_literal(2.0, glsl_dialect()), "2.0");
  EXPECT_EQ(format_literal(2.0, cuda_dialect()), "2.0f");
  EXPECT_EQ(format_literal(0.1, glsl_dialect()), "0.1");
  EXPECT_EQ(format_literal(1e-20, cuda_dialect()), "1e-20f");
  EXPECT_EQ(format_literal(-2.0, glsl_dialect()), "(-2.0)");
  EXPECT_EQ(format_literal(1.0 / 0.0, glsl_dialect()), "uintBitsToFloat(0x7F800000u)");
  for (double v : {1.0 / 3.0, 3.14159265358979, 6.02214076e23, 1.17549435e-38}) {
    const std::string s = format_literal(v, glsl_dialect());
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), static_cast<float>(v)) << s;
  }
}

TEST(CodegenEmit, ParametersAreFieldsOfOneRecordSpelledAlikeInBothDialects) {
  const auto sc = expr::compile_surface("R + r*x", kParams);
  for (const Dialect* d : {&glsl_dialect(), &cuda_dialect()}) {
    const std::string src = emit_surface_functions(sc, 0, *d, kParams, false);
    EXPECT_TRUE(contains(src, "params.p_R")) << src;
    EXPECT_TRUE(contains(src, "params.p_r")) << src;
  }
  // A keyword of either language as a parameter name stays out of the way behind the prefix.
  EXPECT_EQ(param_field("sample"), "p_sample");
  EXPECT_EQ(&dialect_named("cuda"), &cuda_dialect());
  EXPECT_THROW(dialect_named("hlsl"), Error);
}

TEST(CodegenEmit, RefusesAProgramThatReadsTheDirectionWithoutTakingIt) {
  const auto sc = expr::compile_surface("x*y", kParams);
  EXPECT_THROW(emit_function(sc.f_dfdt, glsl_dialect(), {"bad", false, 1}, kParams), Error);
}

}  // namespace
}  // namespace isotrace::codegen
