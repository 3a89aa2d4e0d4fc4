#include "compare/harness/device_notes.h"

#include <algorithm>
#include <regex>
#include <stdexcept>

#include "common/path_ids.h"

namespace isotrace {
namespace {

std::optional<PathFamily> family_of(const std::string& path) {
  const std::optional<PathId> id = parse_path_id(path);
  return id ? std::optional<PathFamily>(path_info(*id).family) : std::nullopt;
}

bool is_glsl(const std::string& path) {
  return family_of(path) == PathFamily::gl;
}

const std::string* find(const std::map<std::string, std::string>& m, const std::string& key) {
  auto it = m.find(key);
  return it == m.end() ? nullptr : &it->second;
}

}  // namespace

bool is_cuda(const std::string& path) {
  return family_of(path) == PathFamily::cuda;
}

bool is_hopper_datacentre(const std::string& device) {
  // A word, not a substring: "H20" must not match inside an unrelated model number.
  static const std::regex hopper(R"((^|[^A-Za-z0-9])(GH200|H100|H200|H800|H20)([^A-Za-z0-9]|$))");
  return std::regex_search(device, hopper);
}

std::string hopper_note(const std::vector<DeviceRun>& runs) {
  std::string device;
  bool compute = false, cuda = false;
  for (const DeviceRun& r : runs) {
    if (device.empty() && is_hopper_datacentre(r.device)) device = r.device;
    compute |= r.path == path_name(PathId::glsl_compute);
    cuda |= is_cuda(r.path);
  }
  if (device.empty()) return "";
  std::string note =
      device +
      " is a Hopper data-centre GPU: it keeps little graphics hardware, and by NVIDIA's H100 "
      "whitepaper only two of its TPCs can run pixel shaders (the part has 8 ROPs). The `glsl` "
      "row (a fragment shader) therefore measures that small raster pipeline, not GLSL against "
      "CUDA. ";
  if (compute && cuda)
    note +=
        "The like-for-like GLSL-vs-CUDA figure is the `glsl-compute` row (glsl-compute / "
        "cuda).";
  else
    note +=
        "The like-for-like GLSL-vs-CUDA figure is the `glsl-compute` row: run with "
        "`--paths glsl-compute,cuda` to get it.";
  return note;
}

std::string driver_of(const std::map<std::string, std::string>& metadata) {
  if (const std::string* gl = find(metadata, "gl.version")) {
    const std::string* backend = find(metadata, "gl.backend");
    return "OpenGL " + *gl + (backend ? " (" + *backend + ")" : "");
  }
  if (const std::string* driver = find(metadata, "cuda.driver")) {
    // cuDriverGetVersion's 1000 * major + 10 * minor, printed as CUDA prints it.
    std::string out = "CUDA driver " + *driver;
    try {
      const int v = std::stoi(*driver);
      out = "CUDA driver " + std::to_string(v / 1000) + "." + std::to_string(v % 1000 / 10);
    } catch (const std::exception&) {
    }
    if (const std::string* nvrtc = find(metadata, "cuda.nvrtc")) out += ", NVRTC " + *nvrtc;
    return out;
  }
  return "none (host code)";
}

std::string specialization_of(const std::map<std::string, std::string>& metadata) {
  const auto it = metadata.find("specialize");
  return it == metadata.end() ? std::string() : it->second;
}

std::string cuda_math_mode(const std::map<std::string, std::string>& metadata) {
  const std::string* math = find(metadata, "cuda.math");
  if (!math) return "";
  // The libm placement where it matters: not under fast math, whose functions are intrinsics,
  // nor in frames of runs older than --cuda-libm (no key; they inlined every function).
  const std::string* libm = find(metadata, "cuda.libm");
  std::string mode = "math " + *math;
  if (libm && *math != "fast") mode += " libm " + *libm;
  // The occupancy asked for, where one was (--cuda-occupancy; "0" leaves ptxas to choose).
  const std::string* occupancy = find(metadata, "cuda.occupancy_asked");
  if (occupancy && *occupancy != "0") mode += " occupancy " + *occupancy;
  return mode;
}

bool is_glsl_vs_cuda(const std::string& path_a, const std::string& path_b) {
  return (is_glsl(path_a) && is_cuda(path_b)) || (is_cuda(path_a) && is_glsl(path_b));
}

}  // namespace isotrace
