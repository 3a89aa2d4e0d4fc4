// "1920x1080" (or "1920X1080") as two integers: the one reading of WIDTHxHEIGHT that --size,
// --sizes, --window, --gl-workgroup and --cuda-block share. Each side is decimal digits only (no
// sign, no space) and must lie in [min_side, max_side]; a number too large for that is refused,
// never wrapped. Tighter bounds (an image's pixel count, a work group's 1024 invocations) are each
// caller's to check; common/image/image_limits.h has the image ones.
#pragma once

#include <charconv>
#include <climits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace isotrace {

// {width, height}, or nullopt unless the text is digits, 'x' or 'X', digits, nothing more, with
// both numbers in [min_side, max_side]. When `why` is given it says what is wrong.
inline std::optional<std::pair<int, int>> parse_width_x_height(std::string_view text,
                                                               int min_side = 0,
                                                               int max_side = INT_MAX,
                                                               std::string* why = nullptr) {
  auto refuse = [why](std::string reason) -> std::optional<std::pair<int, int>> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) return refuse("no 'x' between width and height");
  int sides[2] = {0, 0};
  const std::string_view parts[2] = {text.substr(0, x), text.substr(x + 1)};
  const char* names[2] = {"width", "height"};
  for (int k = 0; k < 2; ++k) {
    const std::string_view part = parts[k];
    if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos)
      return refuse(std::string(names[k]) + " '" + std::string(part) +
                    "' is not a whole number in decimal digits");
    // Parsed as 64 bits first so that "4294967360" is reported as the number it is.
    long long value = 0;
    const auto [end, err] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (err != std::errc() || end != part.data() + part.size() || value < min_side ||
        value > max_side)
      return refuse(std::string(names[k]) + " " + std::string(part) + " is out of range (" +
                    std::to_string(min_side) + " to " + std::to_string(max_side) + ")");
    sides[k] = static_cast<int>(value);
  }
  return std::pair{sides[0], sides[1]};
}

// The most threads of one GPU thread group: what GL guarantees a compute shader's work group
// (1024 invocations, and 1024 along x and along y) and what CUDA allows a thread block.
inline constexpr int kMaxGroupThreads = 1024;

// Whether a group of x by y threads can be launched by every GPU path: each side at least 1,
// at most kMaxGroupThreads in all (the sides are compared first, so the product cannot overflow).
inline bool group_size_fits(int x, int y) {
  return x >= 1 && y >= 1 && x <= kMaxGroupThreads && y <= kMaxGroupThreads &&
         x * y <= kMaxGroupThreads;
}

// --gl-workgroup's and --cuda-block's WIDTHxHEIGHT: {x, y} where group_size_fits, or nullopt.
inline std::optional<std::pair<int, int>> parse_group_size(std::string_view text) {
  const auto size = parse_width_x_height(text);
  if (!size || !group_size_fits(size->first, size->second)) return std::nullopt;
  return size;
}

}  // namespace isotrace
