#include "common/stats/distribution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"
#include "common/stats/percentile.h"
#include "common/text/number_text.h"

namespace isotrace::stats {

namespace {

constexpr int kMaxAutoBins = 64;

Histogram make_histogram(const std::vector<double>& sorted, int bins) {
  Histogram h;
  const double lo = sorted.front(), hi = sorted.back();
  if (lo == hi) bins = 1;  // all samples equal: one bin of zero width holds them
  const double width = (hi - lo) / bins;
  h.edges.resize(size_t(bins) + 1);
  for (int k = 0; k <= bins; ++k) h.edges[size_t(k)] = lo + width * k;
  h.edges.back() = hi;  // exact, whatever the rounding of lo + width * bins
  h.counts.assign(size_t(bins), 0);
  for (double x : sorted) {
    int k = width > 0 ? int((x - lo) / width) : 0;
    k = std::clamp(k, 0, bins - 1);
    // (x - lo) / width can round across an edge; the edges themselves decide.
    while (k > 0 && x < h.edges[size_t(k)]) --k;
    while (k + 1 < bins && x >= h.edges[size_t(k) + 1]) ++k;
    ++h.counts[size_t(k)];
  }
  return h;
}

}  // namespace

Distribution summarize(const std::vector<double>& samples, const SummaryOptions& options) {
  Distribution d;
  d.n = samples.size();
  if (samples.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    d.mean = d.std = d.cv = d.min = d.p25 = d.p50 = d.p75 = d.p95 = d.p99 = d.max = nan;
    return d;
  }
  for (size_t k = 0; k < samples.size(); ++k) {
    if (!std::isfinite(samples[k])) {
      throw Error("sample " + std::to_string(k) + " is not finite (" + number_text(samples[k]) +
                  ")");
    }
  }
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());

  // Two passes (mean, then squared deviations) keep the variance accurate for samples with
  // a large mean and a small spread, as frame times are.
  double sum = 0;
  for (double x : sorted) sum += x;
  d.mean = sum / double(d.n);
  double squares = 0;
  for (double x : sorted) squares += (x - d.mean) * (x - d.mean);
  d.std = d.n > 1 ? std::sqrt(squares / double(d.n - 1)) : 0.0;
  d.cv = d.mean != 0 ? d.std / d.mean : 0.0;

  d.min = sorted.front();
  d.max = sorted.back();
  d.p25 = percentile_sorted(sorted, 0.25);
  d.p50 = percentile_sorted(sorted, 0.50);
  d.p75 = percentile_sorted(sorted, 0.75);
  d.p95 = percentile_sorted(sorted, 0.95);
  d.p99 = percentile_sorted(sorted, 0.99);

  const double iqr = d.p75 - d.p25;
  for (double x : sorted) {
    if (x < d.p25 - 1.5 * iqr || x > d.p75 + 1.5 * iqr) ++d.outliers;
    if (x < d.p25 - 3.0 * iqr || x > d.p75 + 3.0 * iqr) ++d.far_outliers;
  }

  int bins = options.histogram_bins;
  if (bins <= 0) {
    bins = int(std::ceil(std::log2(double(d.n)))) + 1;
    bins = std::clamp(bins, 1, kMaxAutoBins);
  }
  d.histogram = make_histogram(sorted, bins);
  return d;
}

}  // namespace isotrace::stats
