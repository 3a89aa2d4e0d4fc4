// Which channels of a Frame a run writes (--channels; docs/design.md "Channel sets"). Every
// path writes the same set, so that a comparison of paths compares like with like:
//   full     every channel: linear RGBA, Z, the normal (float each) and the four counters
//            (steps, invalid, uncertain, splits): 48 bytes a pixel; what a frame was before
//            sets existed, and the default
//   display  the colour as the viewer shows it, 8-bit RGBA: 4 bytes a pixel, each component
//            quantised by quantize_unorm8 on the device (and on the cpu path alike)
//   depth    Z alone, float, +inf where the ray missed: 4 bytes a pixel. The hit mask is
//            Z < +inf (Frame::hit), so it needs no bytes of its own
// A channel a set lacks is absent from the Frame (an empty vector), never zeros.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isotrace {

enum class ChannelSet { full, display, depth };

std::string_view name_of(ChannelSet s);  // "full", "display", "depth"
std::optional<ChannelSet> parse_channel_set(std::string_view name);
const std::vector<std::string>& channel_set_names();

// The bytes a path writes per pixel for the set: 48, 4, 4.
double bytes_per_pixel(ChannelSet s);

// The display set's rounding rule, the same on every path: c clamped to [0, 1], times 255
// (one float multiply, correctly rounded), rounded to the nearest integer with ties to even
// (CUDA rintf, GLSL roundEven, std::nearbyint in the default rounding mode). Ties to even,
// not GLSL's round(), whose ties are implementation-defined; the multiply and the rounding
// are two operations, so no compiler can fuse them. NaN (a broken pixel) gives 0, as the
// device's fminf/fmaxf clamp does.
inline std::uint8_t quantize_unorm8(float c) {
  const float clamped = std::fmin(std::fmax(c, 0.0f), 1.0f);  // fmax(NaN, 0) = 0
  const float scaled = clamped * 255.0f;  // a float, rounded once (FLT_EVAL_METHOD 0)
  return std::uint8_t(std::nearbyint(scaled));
}

// The float a display frame holds for the byte q: q / 255, so that quantize_unorm8 gives q
// back exactly and every consumer of Frame::rgba reads the display colour unchanged.
inline float unorm8_value(std::uint8_t q) {
  return float(q) / 255.0f;
}

// The display set's readback, `pixels` 32-bit words (R in the low byte, as every GPU path
// writes them), into `rgba` (4 floats a pixel, each q / 255). `words` need not be aligned.
inline void unpack_rgba8(const void* words, std::size_t pixels, float* rgba) {
  const auto* bytes = static_cast<const unsigned char*>(words);
  for (std::size_t k = 0; k < pixels; ++k) {
    std::uint32_t word;
    std::memcpy(&word, bytes + 4 * k, sizeof word);
    for (int c = 0; c < 4; ++c)
      rgba[4 * k + std::size_t(c)] = unorm8_value(std::uint8_t(word >> (8 * c)));
  }
}

}  // namespace isotrace
