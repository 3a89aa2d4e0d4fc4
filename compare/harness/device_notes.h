// What a reader must know about the devices before reading the times (docs/design.md "Paths"):
// a Hopper data-centre GPU keeps little graphics hardware, so its `glsl` (pixel shader) row
// measures that raster pipeline rather than GLSL against CUDA; and a GLSL-vs-CUDA ratio means
// little without the CUDA math mode beside it. Reports of `compare` and `bench` both say so.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace isotrace {

// True for NVIDIA's Hopper data-centre parts by their marketing name (H100, H200, GH200,
// H800, H20) as a word of the device string: "NVIDIA H100 80GB HBM3", GL's
// "NVIDIA H200/PCIe/SSE2". Not for GeForce or RTX parts, whose graphics hardware is whole.
bool is_hopper_datacentre(const std::string& device);

struct DeviceRun {
  std::string path;    // "glsl", "cuda", ...
  std::string device;  // Path::device()
};

// The Hopper note (a paragraph of Markdown-safe text), or empty when no run is on such a part.
// It names the device, says that pixel shaders run there on only a few graphics-capable TPCs
// (NVIDIA's H100 whitepaper: two TPCs; 8 ROPs), and points to the glsl-compute row as the
// like-for-like GLSL-vs-CUDA figure (or says to add that path when it did not run).
std::string hopper_note(const std::vector<DeviceRun>& runs);

// The driver a frame was made with, from the metadata the paths write: the GL version string
// for the glsl paths, the CUDA driver and NVRTC versions for cuda, "none (host code)" for the
// cpu paths.
std::string driver_of(const std::map<std::string, std::string>& metadata);

// "math precise" / "math fmad" / "math fast" for a frame made by the cuda path ("cuda.math" in
// its metadata: --cuda-math), with " libm outline" or " libm inline" (--cuda-libm) after
// precise and fmad where the frame says; else empty.
std::string cuda_math_mode(const std::map<std::string, std::string>& metadata);

// "runtime" / "constants" for a frame made by a GPU path (its "specialize" metadata: how the
// scene's values reached the program, common/codegen/target.h), else empty.
std::string specialization_of(const std::map<std::string, std::string>& metadata);

// True for a path of the CUDA family of the path table (common/path_ids.h).
bool is_cuda(const std::string& path);

// True for a pair of a GLSL path (glsl, glsl-compute) and cuda, either way round: the ratios
// that must carry the CUDA math mode beside them.
bool is_glsl_vs_cuda(const std::string& path_a, const std::string& path_b);

}  // namespace isotrace
