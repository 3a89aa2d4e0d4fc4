#include "common/image/frame_channels.h"

#include "common/error.h"

namespace isotrace {

ChannelSet channel_set_of(const Frame& frame) {
  const bool colour = frame.has_colour(), depth = frame.has_depth();
  const bool rest = frame.has_normals() || frame.has_counts() || !frame.invalid.empty() ||
                    !frame.uncertain.empty() || !frame.splits.empty();
  if (colour && depth) return ChannelSet::full;  // normals and counters are optional in full
  if (colour && !rest) return ChannelSet::display;
  if (depth && !rest) return ChannelSet::depth;
  throw Error("frame carries a mixture of channels that is no channel set (" +
              std::string(colour ? "colour" : "no colour") + ", " + (depth ? "Z" : "no Z") + ", " +
              (rest ? "normals or counters" : "nothing else") + ")");
}

void keep_channel_set(Frame& frame, ChannelSet set) {
  frame.metadata["channels"] = std::string(name_of(set));
  if (set == ChannelSet::full) return;
  const auto empty = [](auto& v) { std::decay_t<decltype(v)>().swap(v); };
  empty(frame.nx);
  empty(frame.ny);
  empty(frame.nz);
  empty(frame.steps);
  empty(frame.invalid);
  empty(frame.uncertain);
  empty(frame.splits);
  if (set == ChannelSet::display) {
    empty(frame.z);
    for (float& c : frame.rgba) c = unorm8_value(quantize_unorm8(c));
  } else {
    empty(frame.rgba);
  }
}

void require_depth(const Frame& frame, const std::string& what) {
  if (frame.has_depth()) return;
  throw Error(what + " needs Z and the hit mask, which --channels " +
                  std::string(name_of(channel_set_of(frame))) +
                  " does not write (use --channels full or depth)",
              {}, "--channels");
}

}  // namespace isotrace
