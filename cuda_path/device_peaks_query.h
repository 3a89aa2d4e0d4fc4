// The peaks of one CUDA device (common/device/device_peaks.h) read from the device: SM count,
// SM clock, memory clock and bus width through cuDeviceGetAttribute, the per-SM FP32 and SFU
// rates from its compute capability.
#pragma once

#include "common/device/device_peaks.h"

namespace isotrace::cuda {

// The peaks of CUDA device `ordinal`, or why there are none: no driver, no such device (the
// count is named), a compute capability the rate table lacks. Makes no context.
DevicePeaksOrWhy read_device_peaks(int ordinal);

// Why CUDA device `ordinal` cannot be opened ("no CUDA device 3 (this host has 1)", or the
// driver's own reason), or nullopt when it exists.
std::optional<std::string> device_missing(int ordinal);

}  // namespace isotrace::cuda
