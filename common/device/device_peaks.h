// A GPU's peak rates, as the floor of a bench row needs them (docs/design.md "Floors"): how many
// FP32 operations, special-function (SFU) results and bytes of memory traffic the card can
// deliver per second. The counts that are attributes of a device (SMs, clocks, bus width) are
// read from the device itself (cuda_path/device_peaks_query.cpp); the per-SM rates are not
// attributes, and come from the compute capability through fp32_and_sfu_per_sm() below.
#pragma once

#include <optional>
#include <string>

namespace isotrace {

// Results per clock cycle per multiprocessor, for one compute capability.
struct SmRates {
  int fp32_lanes = 0;  // 32-bit floating-point add, multiply, multiply-add
  int sfu = 0;         // 32-bit reciprocal, reciprocal square root, log2, exp2, sine, cosine
};

// The CUDA C++ Programming Guide's table "Throughput of Native Arithmetic Instructions (Number
// of Results per Clock Cycle per Multiprocessor)", section "Arithmetic Instructions" (the CUDA 12
// guide; docs.nvidia.com/cuda/cuda-c-programming-guide/#arithmetic-instructions): rows "32-bit
// floating-point add, multiply, multiply-add" and "32-bit floating-point reciprocal, reciprocal
// square root, base-2 logarithm (__log2f), base 2 exponential (exp2f), sine (__sinf), cosine
// (__cosf)". nullopt for a compute capability the table does not list (a newer one): the
// floor then reads n/a and says so, rather than guessing.
std::optional<SmRates> fp32_and_sfu_per_sm(int cc_major, int cc_minor);

struct DevicePeaks {
  std::string name;  // "NVIDIA H100 80GB HBM3"
  int ordinal = 0;   // CUDA device ordinal
  int cc_major = 0, cc_minor = 0;
  int sm_count = 0;             // CU_DEVICE_ATTRIBUTE_MULTIPROCESSOR_COUNT
  double sm_clock_khz = 0;      // CU_DEVICE_ATTRIBUTE_CLOCK_RATE (the boost clock)
  double memory_clock_khz = 0;  // CU_DEVICE_ATTRIBUTE_MEMORY_CLOCK_RATE
  int memory_bus_bits = 0;      // CU_DEVICE_ATTRIBUTE_GLOBAL_MEMORY_BUS_WIDTH
  SmRates per_sm;               // fp32_and_sfu_per_sm(cc)

  // FP32 operations per second: an FMA is two (a multiply and an add), which every lane can
  // retire each cycle, so 2 x lanes x SMs x clock.
  double fp32_ops_per_s() const { return 2.0 * per_sm.fp32_lanes * sm_count * sm_clock_khz * 1e3; }
  double sfu_ops_per_s() const { return double(per_sm.sfu) * sm_count * sm_clock_khz * 1e3; }
  // Bytes per second: double data rate (two transfers a memory clock) over the bus. An H100
  // SXM reports 2619 MHz and 5120 bits: 3.35 TB/s, NVIDIA's figure for the part.
  double bytes_per_s() const { return 2.0 * memory_clock_khz * 1e3 * memory_bus_bits / 8.0; }
};

// The peaks of the card a run uses, or why there are none ("no CUDA driver: libcuda.so.1 not
// found"): what every bench row's floor reads.
struct DevicePeaksOrWhy {
  std::optional<DevicePeaks> peaks;
  std::string why_not;  // non-empty exactly when peaks is missing
};

}  // namespace isotrace
