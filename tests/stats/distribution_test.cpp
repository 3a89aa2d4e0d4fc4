// Distribution summaries of known data.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "common/error.h"
#include "common/stats/distribution.h"

namespace isotrace::stats {
namespace {

TEST(Distribution, MomentsOfATextbookSample) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, squared deviations sum to 32, sample std sqrt(32 / 7).
  const Distribution d = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(d.n, 8u);
  EXPECT_DOUBLE_EQ(d.mean, 5.0);
  EXPECT_DOUBLE_EQ(d.std, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(d.cv, std::sqrt(32.0 / 7.0) / 5.0);
  EXPECT_DOUBLE_EQ(d.min, 2.0);
  EXPECT_DOUBLE_EQ(d.max, 9.0);
  EXPECT_DOUBLE_EQ(d.p50, 4.5);
  // numpy.percentile(x, [25, 75, 95, 99]) = [4.0, 5.5, 8.3, 8.86]
  EXPECT_DOUBLE_EQ(d.p25, 4.0);
  EXPECT_DOUBLE_EQ(d.p75, 5.5);
  EXPECT_NEAR(d.p95, 8.3, 1e-12);
  EXPECT_NEAR(d.p99, 8.86, 1e-12);
}

TEST(Distribution, VarianceStaysAccurateForLargeMeanAndSmallSpread) {
  // Frame times of ~1e6 ms with a spread of 1: a one-pass sum of squares loses all digits.
  std::vector<double> x;
  for (int k = 0; k < 1000; ++k) x.push_back(1e9 + (k % 2 ? 1.0 : -1.0));
  EXPECT_NEAR(summarize(x).std, std::sqrt(1000.0 / 999.0), 1e-6);
}

TEST(Distribution, TukeyFencesCountOutliersAndFarOutliers) {
  // 1..10 then 20 and 100: p25 = 3.75, p75 = 9.25, IQR = 5.5. Fences 1.5 IQR: [-4.5, 17.5];
  // 3 IQR: [-12.75, 25.75]. 20 is an outlier, 100 a far one too.
  std::vector<double> x(10);
  std::iota(x.begin(), x.end(), 1.0);
  x.push_back(20);
  x.push_back(100);
  const Distribution d = summarize(x);
  EXPECT_DOUBLE_EQ(d.p25, 3.75);
  EXPECT_DOUBLE_EQ(d.p75, 9.25);
  EXPECT_EQ(d.outliers, 2u);
  EXPECT_EQ(d.far_outliers, 1u);
}

TEST(Distribution, LowOutliersCountToo) {
  const Distribution d = summarize({-50, 10, 10, 11, 11, 12, 12});
  EXPECT_EQ(d.outliers, 1u);
  EXPECT_EQ(d.far_outliers, 1u);
}

TEST(Distribution, HistogramHasEqualBinsOverTheRangeAndCountsEverySample) {
  // 0..9 in 5 bins of width 1.8: two samples each; the maximum falls in the last bin.
  std::vector<double> x(10);
  std::iota(x.begin(), x.end(), 0.0);
  const Distribution d = summarize(x, {.histogram_bins = 5});
  ASSERT_EQ(d.histogram.counts.size(), 5u);
  ASSERT_EQ(d.histogram.edges.size(), 6u);
  EXPECT_DOUBLE_EQ(d.histogram.edges.front(), 0.0);
  EXPECT_DOUBLE_EQ(d.histogram.edges[1], 1.8);
  EXPECT_DOUBLE_EQ(d.histogram.edges.back(), 9.0);
  for (size_t c : d.histogram.counts) EXPECT_EQ(c, 2u);
}

TEST(Distribution, AutomaticBinCountFollowsSturges) {
  std::vector<double> x(300);
  std::iota(x.begin(), x.end(), 0.0);
  const Distribution d = summarize(x);  // ceil(log2 300) + 1 = 10
  EXPECT_EQ(d.histogram.counts.size(), 10u);
  size_t total = 0;
  for (size_t c : d.histogram.counts) total += c;
  EXPECT_EQ(total, 300u);
}

TEST(Distribution, ConstantSampleHasZeroSpreadAndOneBin) {
  const Distribution d = summarize({3, 3, 3, 3});
  EXPECT_EQ(d.std, 0.0);
  EXPECT_EQ(d.outliers, 0u);
  ASSERT_EQ(d.histogram.counts.size(), 1u);
  EXPECT_EQ(d.histogram.counts[0], 4u);
  EXPECT_EQ(summarize({5}).std, 0.0);
}

TEST(Distribution, EmptySampleGivesNanFiguresAndNEqualZero) {
  const Distribution d = summarize({});
  EXPECT_EQ(d.n, 0u);
  EXPECT_TRUE(std::isnan(d.mean));
  EXPECT_TRUE(std::isnan(d.p99));
  EXPECT_TRUE(d.histogram.counts.empty());
}

TEST(Distribution, NonFiniteSampleIsAnErrorNamingItsIndex) {
  try {
    summarize({1, 2, std::numeric_limits<double>::quiet_NaN()});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("sample 2"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace isotrace::stats
