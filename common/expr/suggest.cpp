#include "common/expr/suggest.h"

#include <algorithm>
#include <numeric>

#include "common/expr/ops.h"

namespace isotrace::expr {

namespace {

// Names longer than this get no suggestion, and are suggested to no one: a typo of a
// 64-character name is not worth the edit-distance table of a megabyte-long one (quadratic in
// the lengths), which an expression and a parameter name could otherwise ask for.
constexpr std::size_t kMaxSuggestedLength = 64;

int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string suggestion(std::string_view name, const std::vector<std::string>& params,
                       bool functions_first) {
  if (name.size() > kMaxSuggestedLength) return "";
  std::vector<std::string> functions;
#define ISOTRACE_OP_NAME(op, spelling, arity, cost) \
  if (arity > 0 && std::string_view(spelling).size() > 1) functions.emplace_back(spelling);
  ISOTRACE_EXPR_OPS(ISOTRACE_OP_NAME)
#undef ISOTRACE_OP_NAME
  std::vector<std::string> variables = params;
  for (const char* v : {"x", "y", "z", "pi"}) variables.emplace_back(v);

  // Within a third of the name's length: "sine" -> "sin", but not "q" -> "x".
  const int limit = std::max(1, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  const auto& first = functions_first ? functions : variables;
  const auto& second = functions_first ? variables : functions;
  for (const auto* list : {&first, &second}) {
    for (const std::string& candidate : *list) {
      if (candidate.size() > kMaxSuggestedLength) continue;
      const int d = edit_distance(name, candidate);
      if (d < best_distance && d < static_cast<int>(std::max(name.size(), candidate.size()))) {
        best = candidate;
        best_distance = d;
      }
    }
  }
  if (best.empty()) return "";
  return " (did you mean '" + best + "'?)";
}

}  // namespace isotrace::expr
