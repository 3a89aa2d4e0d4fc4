#include "common/reference/reference_path.h"

#include "common/cpu/host_frames.h"
#include "common/image/frame_channels.h"

namespace isotrace {

std::string ReferencePath::device() const {
  return host_processor_name(options_.threads) + " (double, interval arithmetic)";
}

RenderResult ReferencePath::render(const Plan& plan, const RenderRequest& request) {
  RenderResult result;
  result.times = time_host_frames(request, [&] { last_ = render_reference(plan, options_); });
  result.frame = reference_frame(plan, last_);
  keep_channel_set(result.frame, channels_);
  result.frame.metadata["device"] = device();
  return result;
}

}  // namespace isotrace
