// Percentiles interpolate linearly between closest ranks (numpy's default), so reports agree
// with a spreadsheet or numpy.percentile on the same CSV.
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/stats/percentile.h"

namespace isotrace::stats {
namespace {

TEST(Percentile, InterpolatesBetweenClosestRanksLikeNumpy) {
  // numpy.percentile([15, 20, 35, 40, 50], [40, 5, 100]) = [29.0, 16.0, 50.0]
  const std::vector<double> x = {15, 20, 35, 40, 50};
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.40), 29.0);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.05), 16.0);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 1.00), 50.0);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.00), 15.0);
  // numpy.percentile([1, 2, 3, 4], 95) = 3.85
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.95), 3.85);
}

TEST(Percentile, MedianOfEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_DOUBLE_EQ(median({7, 1, 3, 100}), 5.0);
  EXPECT_DOUBLE_EQ(median({2, 9, 4}), 4.0);
  EXPECT_DOUBLE_EQ(median({42}), 42.0);
}

TEST(Percentile, ExactRankOfAnInfiniteSampleIsInfiniteNotNan) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(percentile_sorted({1, 2, inf}, 1.0), inf);
  EXPECT_DOUBLE_EQ(percentile_sorted({1, 2, inf}, 0.5), 2.0);
}

TEST(Percentile, EmptySampleAndRankOutsideUnitIntervalAreErrors) {
  EXPECT_THROW(percentile_sorted({}, 0.5), Error);
  EXPECT_THROW(percentile_sorted({1, 2}, 1.5), Error);
  EXPECT_THROW(percentile_sorted({1, 2}, -0.1), Error);
}

}  // namespace
}  // namespace isotrace::stats
