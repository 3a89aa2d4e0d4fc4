#include "common/image/channel_set.h"

namespace isotrace {

std::string_view name_of(ChannelSet s) {
  switch (s) {
    case ChannelSet::full:
      return "full";
    case ChannelSet::display:
      return "display";
    case ChannelSet::depth:
      return "depth";
  }
  return "full";
}

namespace {
constexpr ChannelSet kChannelSets[] = {ChannelSet::full, ChannelSet::display, ChannelSet::depth};
}  // namespace

std::optional<ChannelSet> parse_channel_set(std::string_view name) {
  for (ChannelSet s : kChannelSets)
    if (name == name_of(s)) return s;
  return std::nullopt;
}

const std::vector<std::string>& channel_set_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (ChannelSet s : kChannelSets) n.emplace_back(name_of(s));
    return n;
  }();
  return names;
}

double bytes_per_pixel(ChannelSet s) {
  switch (s) {
    case ChannelSet::full:
      // rgba, z and the normal in float; steps, invalid, uncertain, splits in 32 bits.
      return (4 + 1 + 3) * sizeof(float) + 4 * sizeof(std::uint32_t);
    case ChannelSet::display:
      return 4 * sizeof(std::uint8_t);  // RGBA8, one 32-bit word
    case ChannelSet::depth:
      return sizeof(float);  // Z; a miss is +inf, so the hit mask costs nothing more
  }
  return 0;
}

}  // namespace isotrace
