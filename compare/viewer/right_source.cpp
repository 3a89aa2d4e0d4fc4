// Which path the right side shows, with its fallbacks: cuda where it runs (interop where GL
// shares its GPU, host copy elsewhere), glsl-compute where it does not.
#include "common/error.h"
#include "common/path_ids.h"
#include "compare/paths/path_table.h"
#include "compare/viewer/cuda_interop_source.h"
#include "compare/viewer/view_source.h"
#include "compare/viewer/viewer.h"

namespace isotrace::viewer {

std::vector<std::pair<std::string, std::string>> right_source_choices() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& name : viewer_right_names()) {
    if (name == "auto") continue;
    // The GLSL paths run in the window's own context, which exists: only cuda can be missing.
    std::string why;
    if (path_info(*parse_path_id(name)).family == PathFamily::cuda)
      if (auto reason = unavailable_reason(name, PathOptions{})) why = *reason;
    out.emplace_back(name, why);
  }
  return out;
}

RightSource make_right_source(const std::string& wanted, const gl::Context& window,
                              const PathOptions& options) {
  const std::string cuda = path_name(PathId::cuda), compute = path_name(PathId::glsl_compute);
  std::string name = wanted, note;
  if (name == "auto" || name == cuda) {
    if (auto why = unavailable_reason(cuda, options)) {
      note = cuda + " unavailable (" + *why + "): " + compute + " instead";
      name = compute;
    } else {
      name = cuda;
    }
  }
  const std::optional<PathId> id = parse_path_id(name);
  if (!id || name == path_name(PathId::reference))
    throw Error("unknown path '" + wanted + "' for the right side (auto, " + cuda + ", " + compute +
                    ", " + path_name(PathId::glsl) + ", " + path_name(PathId::cpu) + ")",
                {}, "--right");
  switch (*id) {
    case PathId::cuda: {
      std::string no_interop;
#ifdef ISOTRACE_HAVE_CUDA
      try {
        return {make_cuda_interop_source(window, options), ""};
      } catch (const Error& e) {
        no_interop = e.message();
      }
#endif
      return {
          make_host_source(make_path(cuda, options),
                           "host copy (cuMemcpyDtoH + glTexSubImage2D): no interop, " + no_interop),
          ""};
    }
    case PathId::glsl_compute:
      return {make_glsl_source(glsl::Variant::compute, window, options), note};
    case PathId::glsl:
      return {make_glsl_source(glsl::Variant::fragment, window, options), note};
    case PathId::cpu:
      return {make_host_source(make_path(name, options),
                               "the host: each frame rendered by the cpu path, uploaded "
                               "with glTexSubImage2D"),
              note};
    case PathId::reference:
      break;
  }
  throw Error("path '" + wanted + "' cannot draw the right side", {}, "--right");
}

}  // namespace isotrace::viewer
