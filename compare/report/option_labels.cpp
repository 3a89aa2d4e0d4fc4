#include "compare/report/option_labels.h"

#include <map>

namespace isotrace {

std::string option_label(const std::string& key) {
  // The flag in brackets where one overrides the option, so that a reader can rerun the
  // report's configuration from the table alone.
  static const std::map<std::string, std::string> labels = {
      {"scene", "scene"},
      {"scene.path", "scene file"},
      {"image.width", "image width, px (--size)"},
      {"image.height", "image height, px (--size)"},
      {"camera.eye", "camera position"},
      {"camera.target", "camera target"},
      {"camera.up", "camera up"},
      {"camera.fov_y", "vertical field of view, degrees"},
      {"march.step", "marching step (--step)"},
      {"march.test", "interval test (--test)"},
      {"march.refine", "refiner (--refine)"},
      {"march.tolerance", "final bracket width in t (--tolerance)"},
      {"march.max_refine", "refiner iterations at most"},
      {"march.max_steps", "marching intervals at most"},
      {"march.max_split", "split depth at most"},
      {"march.validity_shrink", "validity check: |f| must fall to this fraction"},
      {"march.frame", "frame surfaces are evaluated in (--frame)"},
      {"precision", "scalar of the march (--precision)"},
      {"shading.shadows", "shadow rays"},
      {"frames", "frames timed (--frames)"},
      {"warmup", "warm-up frames dropped (--warmup)"},
      {"gl", "GL context (--gl)"},
      {"cuda_math", "CUDA math mode (--cuda-math)"},
      {"cuda_libm", "CUDA elementary functions (--cuda-libm)"},
      {"cuda_occupancy", "CUDA warps an SM at least (--cuda-occupancy)"},
      {"specialize", "GPU program specialisation (--specialize)"},
      {"channels", "channels every path wrote (--channels)"},
      {"gl_workgroup", "glsl-compute work group (--gl-workgroup)"},
      {"cuda_block", "cuda thread block (--cuda-block)"},
  };
  if (auto it = labels.find(key); it != labels.end()) return it->second;
  if (key.rfind("params.", 0) == 0) return "parameter " + key.substr(7);
  if (key.rfind("surface[", 0) == 0 && key.back() == ']')
    return "surface " + key.substr(8, key.size() - 9);
  std::string out = key;
  for (char& ch : out)
    if (ch == '.' || ch == '_') ch = ' ';
  return out;
}

}  // namespace isotrace
