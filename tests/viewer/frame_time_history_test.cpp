// The frame-time graph's figures are stats::summarize over the last N frames: the same figures
// the CLI reports.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/stats/distribution.h"
#include "compare/viewer/frame_time_history.h"

namespace isotrace::viewer {
namespace {

TEST(FrameTimeHistory, SummarisesOnlyTheLastCapacityFramesAsTheCliDoes) {
  FrameTimeHistory h(50);
  std::vector<double> all;
  for (int k = 0; k < 130; ++k) {
    const double ms = 1.0 + 0.5 * std::sin(0.37 * k) + (k % 7 == 0 ? 3.0 : 0.0);
    h.push(ms);
    all.push_back(ms);
  }
  ASSERT_EQ(h.size(), 50u);
  const std::vector<double> last(all.end() - 50, all.end());
  EXPECT_EQ(h.samples(), last);
  const stats::Distribution want = stats::summarize(last), got = h.summary();
  EXPECT_EQ(got.n, 50u);
  EXPECT_DOUBLE_EQ(got.p50, want.p50);
  EXPECT_DOUBLE_EQ(got.std, want.std);
  EXPECT_DOUBLE_EQ(got.mean, want.mean);
  // And not the figures of everything pushed: the window really slides.
  EXPECT_NE(got.mean, stats::summarize(all).mean);
}

TEST(FrameTimeHistory, IgnoresTimesThatAreNotFiniteAndIsEmptyAtFirst) {
  FrameTimeHistory h(4);
  EXPECT_EQ(h.summary().n, 0u);
  h.push(std::numeric_limits<double>::quiet_NaN());
  h.push(std::numeric_limits<double>::infinity());
  EXPECT_EQ(h.size(), 0u);
  h.push(2.0);
  EXPECT_EQ(h.summary().n, 1u);
  EXPECT_EQ(h.plot_values(), std::vector<float>{2.0f});
}

}  // namespace
}  // namespace isotrace::viewer
