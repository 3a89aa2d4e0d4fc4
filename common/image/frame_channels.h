// A Frame's channel set (channel_set.h): which one it carries, and the cpu path's way of
// turning a full frame into another set's, with the display set's rounding rule.
#pragma once

#include <string>

#include "common/image/channel_set.h"
#include "common/image/frame.h"

namespace isotrace {

// The set whose channels `frame` carries: full with every channel, display with colour alone,
// depth with Z alone. An isotrace::Error for any other mixture (a broken frame).
ChannelSet channel_set_of(const Frame& frame);

// Keeps the channels of `set` and empties the others; display quantises the colour by
// quantize_unorm8 and stores unorm8_value of each byte, as the GPU paths' readback does.
// Records the set in the metadata ("channels"). `frame` must carry every channel.
void keep_channel_set(Frame& frame, ChannelSet set);

// Throws an isotrace::Error naming `what` (e.g. "accuracy"), the channel it needs and the set
// that lacks it, when `frame` does not carry Z.
void require_depth(const Frame& frame, const std::string& what);

}  // namespace isotrace
