// How the paths of one run are made: the options every path factory of the path table
// (compare/paths/path_table.h) reads its part of. The harness passes them through untouched.
#pragma once

#include <string>

#include "common/codegen/target.h"

namespace isotrace {

struct PathOptions {
  std::string gl = "auto";  // glsl paths: auto | egl | osmesa
  // cuda: how floating point is compiled (--cuda-math; --fast-math is `fast`).
  codegen::CudaMath cuda_math = codegen::CudaMath::fmad;
  bool no_cache = false;    // cuda: bypass the module cache
  std::string arch;         // cuda: override the device's architecture, e.g. sm_90
  std::string gl_workgroup = "8x8";  // glsl-compute: the work-group size, WIDTHxHEIGHT
  // The scalar of the march (--precision): double on the cpu path; the GPU paths refuse it.
  codegen::Precision precision = codegen::Precision::f32;
  // Every GPU path: how the plan's values reach the program (common/codegen/target.h).
  codegen::Specialization specialize = codegen::kDefaultSpecialization;
};

}  // namespace isotrace
