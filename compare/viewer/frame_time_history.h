// The last N frame times of one path, summarised by stats::summarize: the same figures (median,
// standard deviation) that `isotrace compare` and `bench` report, over a sliding window.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "common/stats/distribution.h"

namespace isotrace::viewer {

class FrameTimeHistory {
 public:
  explicit FrameTimeHistory(size_t capacity = 240) : capacity_(capacity ? capacity : 1) {}

  // A frame's time in ms; the oldest drops out once `capacity` are held. Non-finite times (a
  // timer that gave nothing) are ignored: summarize would reject them.
  void push(double ms);
  void clear() { samples_.clear(); }

  size_t size() const { return samples_.size(); }
  size_t capacity() const { return capacity_; }
  std::vector<double> samples() const { return {samples_.begin(), samples_.end()}; }
  std::vector<float> plot_values() const { return {samples_.begin(), samples_.end()}; }
  // n = 0 (and every figure 0) while empty.
  stats::Distribution summary() const;

 private:
  size_t capacity_;
  std::deque<double> samples_;  // oldest first
};

}  // namespace isotrace::viewer
