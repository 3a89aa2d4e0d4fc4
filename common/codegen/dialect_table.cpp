// What every dialect shares: table building, pattern substitution, literal formatting.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "common/codegen/dialect_table.h"
#include "common/error.h"

namespace isotrace::codegen {

Dialect build_dialect(Dialect base,
                      std::initializer_list<std::pair<expr::Op, std::string>> spellings) {
  for (const auto& [op, pattern] : spellings) base.ops[static_cast<int>(op)] = pattern;
  for (int i = 0; i < kOpCount; ++i) {
    const expr::OpInfo& info = expr::op_info(static_cast<expr::Op>(i));
    if (info.arity > 0 && base.ops[i].empty())
      throw std::logic_error("dialect " + base.name + " has no spelling for op " +
                             std::string(info.name));
  }
  return base;
}

std::string substitute(std::string pattern, const std::string& key, const std::string& value) {
  const std::string token = "{" + key + "}";
  for (std::size_t at = pattern.find(token); at != std::string::npos;
       at = pattern.find(token, at + value.size()))
    pattern.replace(at, token.size(), value);
  return pattern;
}

std::string format_literal(double v, const Dialect& d) {
  const bool f64 = d.precision == Precision::f64;
  // The generated code computes in the dialect's scalar: a float program's literal is the
  // float nearest v, a double program's v itself.
  const double f = f64 ? v : static_cast<double>(static_cast<float>(v));
  if (std::isnan(f)) return d.nan;
  if (std::isinf(f)) return f > 0 ? d.infinity : "(-" + d.infinity + ")";
  char buf[40];
  // 9 digits round-trip any float, 17 any double; the shortest that does is printed.
  for (int precision = 1; precision <= (f64 ? 17 : 9); ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, f);
    if (f64 ? std::strtod(buf, nullptr) == f : std::strtof(buf, nullptr) == static_cast<float>(f))
      break;
  }
  std::string s(buf);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  s += d.literal_suffix;
  if (std::signbit(f)) s = "(" + s + ")";  // so that "-{0}" never becomes "--1.0"
  return s;
}

const Dialect& dialect_named(const std::string& name) {
  if (name == "glsl") return glsl_dialect();
  if (name == "cuda") return cuda_dialect();
  throw Error("unknown code dialect '" + name + "' (expected glsl or cuda)");
}

}  // namespace isotrace::codegen
