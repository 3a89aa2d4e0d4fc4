#include "common/scene/key_suggestion.h"

#include <algorithm>
#include <cctype>

namespace isotrace {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

int edit_distance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  // Three rows suffice: the transposition rule looks back two rows.
  std::vector<int> before(m + 1), previous(m + 1), current(m + 1);
  for (size_t j = 0; j <= m; ++j) previous[j] = int(j);
  for (size_t i = 1; i <= n; ++i) {
    current[0] = int(i);
    for (size_t j = 1; j <= m; ++j) {
      const int substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

std::string closest_name(std::string_view word, const std::vector<std::string>& known) {
  // Within two edits of a known name means within two characters of its length; anything
  // longer is no typo, and its edit-distance table (quadratic in the lengths) is not built.
  constexpr std::size_t kMaxWordLength = 64;
  if (word.size() > kMaxWordLength) return {};
  const std::string w = lower(word);
  std::string best;
  int best_distance = 3;  // more than 2 edits is no longer a typo
  for (const std::string& name : known) {
    const int d = edit_distance(w, lower(name));
    // Half the letters changed is no longer a typo: "g" is one edit from "f" but means nothing.
    const int longer = int(std::max(w.size(), name.size()));
    if (d < best_distance && 2 * d <= longer) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& known) {
  const std::string name = closest_name(word, known);
  return name.empty() ? std::string() : " (did you mean '" + name + "'?)";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace isotrace
