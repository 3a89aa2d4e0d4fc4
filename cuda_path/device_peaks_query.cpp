#include "cuda_path/device_peaks_query.h"

#include <string>

#include "common/error.h"
#include "cuda_path/driver_api.h"

namespace isotrace::cuda {

std::optional<std::string> device_missing(int ordinal) {
  if (auto why = Driver::unavailable_reason()) return why;
  const Driver& d = Driver::get();
  int count = 0;
  if (CUresult r = d.cuDeviceGetCount(&count); r != CUDA_SUCCESS)
    return "cuDeviceGetCount: " + d.describe(r);
  if (ordinal < 0 || ordinal >= count)
    return "no CUDA device " + std::to_string(ordinal) + " (this host has " +
           std::to_string(count) + ")";
  return std::nullopt;
}

DevicePeaksOrWhy read_device_peaks(int ordinal) {
  DevicePeaksOrWhy out;
  if (Driver::unavailable_reason()) {
    out.why_not = "no CUDA device to read peaks from: " + *Driver::unavailable_reason();
    return out;
  }
  if (auto why = device_missing(ordinal)) {
    out.why_not = *why;
    return out;
  }
  try {
    const Driver& d = Driver::get();
    CUdevice device = 0;
    ISOTRACE_CU(d, cuDeviceGet(&device, ordinal));
    char name[256] = {};
    ISOTRACE_CU(d, cuDeviceGetName(name, int(sizeof name - 1), device));
    auto attribute = [&](CUdevice_attribute a) {
      int v = 0;
      ISOTRACE_CU(d, cuDeviceGetAttribute(&v, a, device));
      return v;
    };
    DevicePeaks p;
    p.name = name;
    p.ordinal = ordinal;
    p.cc_major = attribute(CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MAJOR);
    p.cc_minor = attribute(CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MINOR);
    p.sm_count = attribute(CU_DEVICE_ATTRIBUTE_MULTIPROCESSOR_COUNT);
    p.sm_clock_khz = attribute(CU_DEVICE_ATTRIBUTE_CLOCK_RATE);
    p.memory_clock_khz = attribute(CU_DEVICE_ATTRIBUTE_MEMORY_CLOCK_RATE);
    p.memory_bus_bits = attribute(CU_DEVICE_ATTRIBUTE_GLOBAL_MEMORY_BUS_WIDTH);
    const auto rates = fp32_and_sfu_per_sm(p.cc_major, p.cc_minor);
    if (!rates) {
      out.why_not = p.name + ": compute capability " + std::to_string(p.cc_major) + "." +
                    std::to_string(p.cc_minor) +
                    " is not in the table of FP32 and SFU rates (common/device/device_peaks.cpp)";
      return out;
    }
    p.per_sm = *rates;
    if (p.sm_count <= 0 || p.sm_clock_khz <= 0 || p.memory_clock_khz <= 0 ||
        p.memory_bus_bits <= 0) {
      out.why_not = p.name + ": the driver reports no SM count, clock or memory bus";
      return out;
    }
    out.peaks = p;
  } catch (const Error& e) {
    out.why_not = "reading the CUDA device's peaks: " + e.message();
  }
  return out;
}

}  // namespace isotrace::cuda
