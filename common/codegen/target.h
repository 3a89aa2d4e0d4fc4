// What a generated program is for, and how it is specialised. Both are choices of the program
// description (common/codegen/program.h), the same for every language it is printed in.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isotrace::codegen {

// The entry point a program is printed with: a GLSL fragment shader over a full-screen
// triangle (the `glsl` path), a GLSL compute shader (`glsl-compute`), or a CUDA kernel
// compiled by NVRTC (`cuda`). The first two are the GLSL dialect, the third the CUDA dialect.
enum class Target { glsl_fragment, glsl_compute, cuda_kernel };

// How the values of a plan reach its program (docs/design.md "Specialisation"):
//   runtime    the scene's values (camera, image size, step, tolerance, iteration caps, lights,
//              materials, bounds, surface kinds and count) and the parameters are read from
//              memory at run time: GLSL uniform block, CUDA __constant__ memory. The program
//              text depends only on what decides the code: the expressions, the interval test,
//              the refiner, the split depth and whether shadow rays exist. Moving the camera or
//              a parameter recompiles nothing.
//   constants  every one of those values is compiled into the program as a literal, so the
//              compiler folds them, unrolls the loops over surfaces and lights and drops the
//              branches for surface kinds the scene lacks. Any change recompiles.
// Both dialects apply the same policy: a GLSL-against-CUDA figure compares languages, not
// code-generation policies.
enum class Specialization { runtime, constants };

std::string_view name_of(Target target);     // "glsl-fragment", "glsl-compute", "cuda"
std::string_view name_of(Specialization s);  // "runtime", "constants"
std::optional<Specialization> parse_specialization(std::string_view name);
const std::vector<std::string>& specialization_names();

// How the cuda path compiles floating-point arithmetic (NVRTC options; docs/design.md
// "Generated programs"):
//   precise  no FMA contraction (--fmad=false), IEEE division and square root, no flush to
//            zero: each operation rounds as the cpu path's does
//   fmad     NVRTC's default: IEEE division and square root, a * b + c contracted to FMA
//   fast     --use_fast_math: approximate division, square root, sin/cos/exp/log, flush to
//            zero, and FMA (GLSL's sin/cos on NVIDIA are the fast ones too)
enum class CudaMath { precise, fmad, fast };

std::string_view name_of(CudaMath m);  // "precise", "fmad", "fast"
std::optional<CudaMath> parse_cuda_math(std::string_view name);
const std::vector<std::string>& cuda_math_names();

// Where the cuda path's large elementary functions (sin, cos, tan, sincos, pow, atan2) live in
// the kernel (--cuda-libm; common/march/core_math.h):
//   inline   NVRTC inlines each precise function at every call, slow path and all (NVRTC's own
//            placement)
//   outline  one out-of-line copy of each, called from every site: a kernel of many calls stays
//            small enough for the instruction caches, at the price of a call and its registers.
//            The small ones (exp, log, atan, asin, acos) stay inline.
// Under --cuda-math fast the functions are SFU intrinsics, the same either way.
enum class CudaLibm { inline_calls, outline };
// outline, by measurement on an H100 (docs/cuda-kernel.md "Out-of-line libm").
inline constexpr CudaLibm kDefaultCudaLibm = CudaLibm::outline;

std::string_view name_of(CudaLibm l);  // "inline", "outline"
std::optional<CudaLibm> parse_cuda_libm(std::string_view name);
const std::vector<std::string>& cuda_libm_names();

// --cuda-occupancy's bound: the most warps an SM holds on any architecture the cuda path
// targets (sm_80, sm_90: 64); the resident blocks the kernel asks for are rounded up from it
// (cuda_path.h, min_blocks_for).
inline constexpr int kMaxCudaOccupancyWarps = 64;

// The scalar a path marches in (--precision): float, or double. The cpu path has both (the
// core is a template over the scalar); the cuda dialect prints either, with the core
// instantiated in it; the GLSL dialect prints either, with what GLSL lacks in double (its
// transcendental functions, the twin's float-only interval arithmetic) refused by name
// (dialect_glsl.cpp). Frames are float whatever the march (docs/design.md "Precision and math
// modes").
enum class Precision { f32, f64 };

std::string_view name_of(Precision p);  // "float", "double"
std::optional<Precision> parse_precision(std::string_view name);
const std::vector<std::string>& precision_names();

// The policy the commands use when none is asked for (chosen by measurement: README.md).
inline constexpr Specialization kDefaultSpecialization = Specialization::runtime;

}  // namespace isotrace::codegen
