#include "common/stats/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/stats/percentile.h"

namespace isotrace::stats {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): fully specified here, unlike std::uniform_int_
// distribution, whose output differs between standard libraries.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // An index in [0, n) by multiply-high (Lemire), without the bias of a modulo.
  size_t below(size_t n) { return size_t((unsigned __int128)next() * n >> 64); }

 private:
  uint64_t state_;
};

void check_sample(const std::vector<double>& s, const char* name) {
  if (s.empty()) throw Error(std::string("ratio of medians: sample ") + name + " is empty");
  for (size_t k = 0; k < s.size(); ++k) {
    if (!std::isfinite(s[k])) {
      throw Error(std::string("ratio of medians: sample ") + name + "[" + std::to_string(k) +
                  "] is not finite");
    }
  }
}

double resampled_median(const std::vector<double>& s, SplitMix64& rng, std::vector<double>& buf) {
  buf.resize(s.size());
  for (double& x : buf) x = s[rng.below(s.size())];
  const size_t mid = buf.size() / 2;
  std::nth_element(buf.begin(), buf.begin() + long(mid), buf.end());
  if (buf.size() % 2 == 1) return buf[mid];
  const double upper = buf[mid];
  const double lower = *std::max_element(buf.begin(), buf.begin() + long(mid));
  return 0.5 * (lower + upper);
}

}  // namespace

RatioEstimate median_ratio(const std::vector<double>& a, const std::vector<double>& b,
                           const BootstrapOptions& options) {
  check_sample(a, "a");
  check_sample(b, "b");
  if (options.resamples < 1 || !(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw Error("ratio of medians: need at least one resample and a confidence in (0, 1)");
  }
  const double mb = median(b);
  if (!(mb > 0.0)) throw Error("ratio of medians: median of sample b is not positive");

  RatioEstimate r;
  r.ratio = median(a) / mb;
  r.confidence = options.confidence;
  r.resamples = options.resamples;
  r.seed = options.seed;

  SplitMix64 rng(options.seed);
  std::vector<double> ratios(size_t(options.resamples));
  std::vector<double> buf;
  for (double& ratio : ratios) {
    const double ra = resampled_median(a, rng, buf);
    const double rb = resampled_median(b, rng, buf);
    // A resample of b may hold only zeros: the ratio is then +inf, or 1 when a's is 0 too.
    ratio = rb > 0 ? ra / rb : (ra > 0 ? HUGE_VAL : 1.0);
  }
  std::sort(ratios.begin(), ratios.end());
  const double tail = 0.5 * (1.0 - options.confidence);
  r.lo = percentile_sorted(ratios, tail);
  r.hi = percentile_sorted(ratios, 1.0 - tail);
  return r;
}

}  // namespace isotrace::stats
