#include "compare/viewer/frame_time_history.h"

#include <cmath>

namespace isotrace::viewer {

void FrameTimeHistory::push(double ms) {
  if (!std::isfinite(ms)) return;
  samples_.push_back(ms);
  while (samples_.size() > capacity_) samples_.pop_front();
}

stats::Distribution FrameTimeHistory::summary() const {
  if (samples_.empty()) return {};
  return stats::summarize(samples());
}

}  // namespace isotrace::viewer
