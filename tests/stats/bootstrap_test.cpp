// Ratio of medians with a reproducible bootstrap interval.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "common/error.h"
#include "common/stats/bootstrap.h"

namespace isotrace::stats {
namespace {

// A deterministic, skewed "frame time" sample: base plus a tail, like real frames.
std::vector<double> frame_times(size_t n, double base, uint32_t seed) {
  std::vector<double> x;
  uint32_t s = seed;
  for (size_t k = 0; k < n; ++k) {
    s = s * 1664525u + 1013904223u;  // Numerical Recipes LCG: fixed, portable
    const double u = double(s >> 8) / double(1u << 24);
    x.push_back(base * (1.0 + 0.1 * u + (u > 0.97 ? 2.0 : 0.0)));
  }
  return x;
}

TEST(Bootstrap, RatioIsTheRatioOfMediansAndConstantSamplesGiveAPointInterval) {
  const RatioEstimate r = median_ratio({4, 4, 4, 4}, {2, 2, 2});
  EXPECT_DOUBLE_EQ(r.ratio, 2.0);
  EXPECT_DOUBLE_EQ(r.lo, 2.0);
  EXPECT_DOUBLE_EQ(r.hi, 2.0);
  EXPECT_EQ(r.resamples, 2000);
  EXPECT_DOUBLE_EQ(r.confidence, 0.95);
}

TEST(Bootstrap, IntervalBracketsTheEstimateOfAScaledCopy) {
  const std::vector<double> b = frame_times(300, 1.0, 7);
  std::vector<double> a;
  for (double x : b) a.push_back(3.0 * x);
  const RatioEstimate r = median_ratio(a, b);
  EXPECT_DOUBLE_EQ(r.ratio, 3.0);
  EXPECT_LT(r.lo, 3.0);
  EXPECT_GT(r.hi, 3.0);
  EXPECT_LT(r.hi - r.lo, 0.2);  // 300 frames pin a 3x ratio to within a few percent
}

TEST(Bootstrap, SameSeedGivesTheSameIntervalAndAnotherSeedAnother) {
  const std::vector<double> a = frame_times(200, 2.0, 1), b = frame_times(150, 1.0, 2);
  const RatioEstimate r1 = median_ratio(a, b), r2 = median_ratio(a, b);
  EXPECT_EQ(r1.lo, r2.lo);
  EXPECT_EQ(r1.hi, r2.hi);
  const RatioEstimate r3 = median_ratio(a, b, {.seed = 12345});
  EXPECT_TRUE(r3.lo != r1.lo || r3.hi != r1.hi);
  EXPECT_EQ(r3.seed, 12345u);
}

TEST(Bootstrap, MoreFramesGiveANarrowerInterval) {
  const RatioEstimate small = median_ratio(frame_times(30, 2.0, 3), frame_times(30, 1.0, 4));
  const RatioEstimate large = median_ratio(frame_times(3000, 2.0, 3), frame_times(3000, 1.0, 4));
  EXPECT_LT(large.hi - large.lo, 0.5 * (small.hi - small.lo));
  EXPECT_NEAR(large.ratio, 2.0, 0.02);
}

TEST(Bootstrap, HigherConfidenceGivesAWiderInterval) {
  const std::vector<double> a = frame_times(100, 2.0, 5), b = frame_times(100, 1.0, 6);
  const RatioEstimate r80 = median_ratio(a, b, {.confidence = 0.80});
  const RatioEstimate r99 = median_ratio(a, b, {.confidence = 0.99});
  EXPECT_LE(r99.lo, r80.lo);
  EXPECT_GE(r99.hi, r80.hi);
  EXPECT_GT(r99.hi - r99.lo, r80.hi - r80.lo);
}

TEST(Bootstrap, EmptyNonFiniteOrZeroMedianSamplesAreErrors) {
  EXPECT_THROW(median_ratio({}, {1}), Error);
  EXPECT_THROW(median_ratio({1}, {}), Error);
  EXPECT_THROW(median_ratio({1, NAN}, {1}), Error);
  EXPECT_THROW(median_ratio({1}, {0, 0, 1}), Error);
  EXPECT_THROW(median_ratio({1}, {1}, {.resamples = 0}), Error);
}

}  // namespace
}  // namespace isotrace::stats
