// How the paths of one run are made: the options every path factory of the path table
// (compare/paths/path_table.h) reads its part of. The harness passes them through untouched.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>

#include "common/codegen/target.h"
#include "common/error.h"
#include "common/image/channel_set.h"
#include "common/size_text.h"

namespace isotrace {

struct PathOptions {
  std::string gl = "auto";  // glsl paths: auto | egl | osmesa
  // cuda: how floating point is compiled (--cuda-math; --fast-math is `fast`).
  codegen::CudaMath cuda_math = codegen::CudaMath::fmad;
  // cuda: the elementary functions inlined at every call or called out of line (--cuda-libm).
  codegen::CudaLibm cuda_libm = codegen::kDefaultCudaLibm;
  // cuda: the warps an SM should hold at least, ptxas capping the registers to fit
  // (--cuda-occupancy); 0: ptxas decides.
  int cuda_occupancy = 0;
  bool no_cache = false;             // cuda: bypass the module cache
  std::string arch;                  // cuda: override the device's architecture, e.g. sm_90
  std::string gl_workgroup = "8x8";  // glsl-compute: the work-group size, WIDTHxHEIGHT
  std::string cuda_block = "8x8";    // cuda: the thread block, WIDTHxHEIGHT (--cuda-block)
  // The scalar of the march (--precision): double on the cpu path; the GPU paths refuse it.
  codegen::Precision precision = codegen::Precision::f32;
  // Every GPU path: how the plan's values reach the program (common/codegen/target.h).
  codegen::Specialization specialize = codegen::kDefaultSpecialization;
  // Every GPU path: the card, by CUDA ordinal (--device). cuda opens that device; EGL takes the
  // device that EGL_NV_device_cuda names so, or where no EGL device is NVIDIA's, the N-th one.
  // -1: not chosen (cuda device 0; EGL's first device that gives GL 4.5, else OSMesa).
  int device = -1;
  // Every path: the channels a frame writes (--channels full|display|depth; channel_set.h).
  // One set for every path of a run, so that a comparison compares like with like.
  ChannelSet channels = ChannelSet::full;
  // Every path: the steps channel counts the interval test's samples alone, not every
  // evaluation (Frame's kStepsOfSamples). Not a user's option: the bench renders such a frame
  // beside the counted one, so that the floor prices samples at the program they run
  // (counted_work.h). The march and every other channel are the same.
  bool count_samples_only = false;
  // Paths whose frames take seconds (the cpu path): called with (rows done, rows) while a frame
  // renders. Not a user's option: the CLI's progress bar, the one thing that prints progress
  // (only on a terminal, never with --quiet). Empty: nothing is said.
  std::function<void(size_t rows_done, size_t rows)> row_progress;
};

// --cuda-occupancy as a report says it: "16 warps an SM", or "ptxas's choice" for 0.
inline std::string cuda_occupancy_text(int warps) {
  return warps > 0 ? std::to_string(warps) + " warps an SM" : "ptxas's choice";
}

// The cuda thread block of `options` ({width, height}); an isotrace::Error naming --cuda-block
// unless it is WIDTHxHEIGHT with at most 1024 threads (parse_group_size).
inline std::pair<int, int> cuda_block_of(const PathOptions& options) {
  const auto block = parse_group_size(options.cuda_block);
  if (!block)
    throw Error("--cuda-block: expected WIDTHxHEIGHT with at most 1024 threads, got '" +
                    options.cuda_block + "'",
                {}, "--cuda-block");
  return *block;
}

}  // namespace isotrace
