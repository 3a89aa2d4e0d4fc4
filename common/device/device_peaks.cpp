#include "common/device/device_peaks.h"

namespace isotrace {

std::optional<SmRates> fp32_and_sfu_per_sm(int cc_major, int cc_minor) {
  // The guide's columns, compute capability by compute capability (see the header).
  struct Row {
    int major, minor;
    SmRates rates;
  };
  static constexpr Row kRows[] = {
      {7, 0, {64, 16}},  {7, 2, {64, 16}},  {7, 5, {64, 16}},  {8, 0, {64, 16}},
      {8, 6, {128, 16}}, {8, 7, {128, 16}}, {8, 9, {128, 16}}, {9, 0, {128, 16}},
  };
  for (const Row& r : kRows)
    if (r.major == cc_major && r.minor == cc_minor) return r.rates;
  return std::nullopt;
}

}  // namespace isotrace
