// Percentiles by linear interpolation between closest ranks (Hyndman & Fan's type 7, the
// default of numpy and R), so figures agree with what an analyst recomputes from a CSV.
#pragma once

#include <vector>

namespace isotrace::stats {

// q in [0, 1]. `sorted` must be ascending and non-empty (isotrace::Error otherwise).
// With h = (n - 1) q: x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
double percentile_sorted(const std::vector<double>& sorted, double q);

// Sorts a copy first.
double percentile(std::vector<double> values, double q);
double median(std::vector<double> values);

}  // namespace isotrace::stats
