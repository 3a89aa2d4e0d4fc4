#include "compare/harness/gpu_clock.h"

#include "common/path_ids.h"

namespace isotrace {

std::string gpu_time_not_meaningful(const std::string& path, const std::string& device) {
  const std::optional<PathId> id = parse_path_id(path);
  if (!id) return "";
  const PathInfo& info = path_info(*id);
  const bool fragment = info.emitter == codegen::Target::glsl_fragment;
  if (fragment && device.find("llvmpipe") != std::string::npos)
    return "llvmpipe runs the fragment work at the flush, after the GL timer query ends, so "
           "the GPU time does not bracket the frame; read the wall time";
  return "";
}

}  // namespace isotrace
