#include "common/stats/percentile.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/text/number_text.h"

namespace isotrace::stats {

double percentile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw Error("percentile of no samples");
  if (!(q >= 0.0 && q <= 1.0)) {
    throw Error("percentile rank " + number_text(q) + " is outside [0, 1]");
  }
  const double h = double(sorted.size() - 1) * q;
  const size_t lo = size_t(std::floor(h));
  const double frac = h - double(lo);
  // An exact rank returns the sample itself, so an infinite sample never meets 0 * inf.
  if (frac == 0.0 || lo + 1 >= sorted.size()) return sorted[lo];
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return percentile_sorted(values, q);
}

double median(std::vector<double> values) {
  return percentile(std::move(values), 0.5);
}

}  // namespace isotrace::stats
