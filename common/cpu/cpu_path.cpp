#include "common/cpu/cpu_path.h"

#include "common/cpu/host_frames.h"
#include "common/image/frame_channels.h"

namespace isotrace {

std::string CpuPath::device() const {
  return host_processor_name(options_.threads);
}

RenderResult CpuPath::render(const Plan& plan, const RenderRequest& request) {
  RenderResult result;
  result.times = time_host_frames(request, [&] {
    result.frame = options_.double_precision ? render_frame<double>(plan, options_)
                                             : render_frame<float>(plan, options_);
    keep_channel_set(result.frame, options_.channels);  // timed: the path's own writes
  });
  result.frame.metadata["device"] = device();
  return result;
}

}  // namespace isotrace
