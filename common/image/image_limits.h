// The one bound on image sizes, for every path, every reader and every writer: a scene's
// [image], --size and friends, Frame, and the EXR and PNG readers all check against it, with
// the arithmetic done in 64 bits and checked, so that no size wraps into a small one or ends
// in a bare std::bad_alloc.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "common/error.h"
#include "common/size_text.h"

namespace isotrace {

// Longest side. Matches the largest textures and framebuffers GL 4.5 drivers commonly offer.
inline constexpr int kMaxImageSide = 16384;
// Most pixels in all: 2^25, so that 8K UHD (7680 x 4320) fits while one Frame stays near 1.3 GB.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 25;
// What one pixel of a Frame costs: RGBA, Z, N.X N.Y N.Z, steps and invalid, four bytes each.
inline constexpr std::int64_t kFrameChannels = 10;
inline constexpr std::int64_t kFrameBytesPerChannel = 4;

// width x height x channels x bytes_per_channel, or nullopt when a factor is negative or the
// product does not fit in 64 bits.
inline std::optional<std::int64_t> image_bytes(std::int64_t width, std::int64_t height,
                                               std::int64_t channels,
                                               std::int64_t bytes_per_channel) {
  if (width < 0 || height < 0 || channels < 0 || bytes_per_channel < 0) return std::nullopt;
  std::int64_t product = 0;
  if (__builtin_mul_overflow(width, height, &product) ||
      __builtin_mul_overflow(product, channels, &product) ||
      __builtin_mul_overflow(product, bytes_per_channel, &product))
    return std::nullopt;
  return product;
}

// Why a width x height image is refused ("image 100000x100000 is too large: ..."), or "" when
// each side lies in [1, kMaxImageSide] and the pixel count within kMaxImagePixels.
// (Built by appending: GCC 12 warns falsely, -Wrestrict, on "lit" + std::string chains.)
inline std::string image_size_problem(std::int64_t width, std::int64_t height) {
  std::string out = "image ";
  out += std::to_string(width);
  out += 'x';
  out += std::to_string(height);
  if (width < 1 || height < 1) {
    out += " is empty: width and height must be at least 1";
    return out;
  }
  const std::optional<std::int64_t> pixels = image_bytes(width, height, 1, 1);
  if (width <= kMaxImageSide && height <= kMaxImageSide && pixels && *pixels <= kMaxImagePixels)
    return {};
  out += " is too large: each side at most ";
  out += std::to_string(kMaxImageSide);
  out += " and at most ";
  out += std::to_string(kMaxImagePixels);
  out += " pixels in all (8K UHD, 7680x4320, fits)";
  if (const auto bytes = image_bytes(width, height, kFrameChannels, kFrameBytesPerChannel)) {
    out += "; a frame of that size would need ";
    out += std::to_string(*bytes / (std::int64_t(1) << 20));
    out += " MiB";
  }
  return out;
}

// Throws isotrace::Error(problem, where, key) unless image_size_problem is "".
inline void check_image_size(std::int64_t width, std::int64_t height,
                             const SourceLocation& where = {}, const std::string& key = {}) {
  const std::string problem = image_size_problem(width, height);
  if (!problem.empty()) throw Error(problem, where, key);
}

// WIDTHxHEIGHT text (common/size_text.h) as an image size within the bounds above; anything
// else is an isotrace::Error under `key` saying what was expected and what the bounds are.
inline std::pair<int, int> read_image_size(std::string_view text, const std::string& key) {
  std::string why;
  const auto size = parse_width_x_height(text, 1, kMaxImageSide, &why);
  if (!size) {
    std::string message = "expected WIDTHxHEIGHT, each side an integer from 1 to ";
    message += std::to_string(kMaxImageSide);
    message += ", got '";
    message += text;
    message += "': ";
    message += why;
    throw Error(message, {}, key);
  }
  check_image_size(size->first, size->second, {}, key);
  return *size;
}

}  // namespace isotrace
