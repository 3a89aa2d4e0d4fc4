// Renders a whole Frame with the marching core on the host, multi-threaded over rows.
#pragma once

#include <cstddef>
#include <functional>

#include "common/image/frame.h"
#include "common/plan.h"

namespace isotrace {

struct CpuRenderOptions {
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  // Called with (rows done, rows) as rows finish, once the frame has taken over a second (a
  // short frame says nothing), on the thread that called render_frame. The path prints
  // nothing itself: the caller's progress bar knows whether stderr is a terminal and --quiet.
  std::function<void(size_t rows_done, size_t rows)> progress;
  bool highlight_invalid = false;  // paint rays that met an invalid root first magenta
  bool double_precision = false;   // the cpu path marches in double (--precision double)
  // The channels the path keeps (--channels): every one is computed, then the set's are kept,
  // the display colour quantised by the GPU paths' rule (common/image/frame_channels.h).
  ChannelSet channels = ChannelSet::full;
  // The steps channel counts the march's samples alone (Frame's kStepsOfSamples).
  bool count_samples_only = false;
};

// One frame of the plan's image size. R = float is the cpu path (the GPU's arithmetic);
// R = double marches in double and rounds only the stored channels. Throws isotrace::Error.
template <class R>
Frame render_frame(const Plan& plan, const CpuRenderOptions& options = {});

extern template Frame render_frame<float>(const Plan&, const CpuRenderOptions&);
extern template Frame render_frame<double>(const Plan&, const CpuRenderOptions&);

}  // namespace isotrace
