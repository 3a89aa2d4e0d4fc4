#include "common/path_ids.h"

#include <stdexcept>

namespace isotrace {
namespace {

constexpr std::optional<codegen::Target> emitter_of_none = std::nullopt;
constexpr std::optional<codegen::Target> emitter_of_glsl_fragment = codegen::Target::glsl_fragment;
constexpr std::optional<codegen::Target> emitter_of_glsl_compute = codegen::Target::glsl_compute;
constexpr std::optional<codegen::Target> emitter_of_cuda_kernel = codegen::Target::cuda_kernel;

const PathInfo kPaths[] = {
#define ISOTRACE_PATH_ROW(id, name, family, clock, emitter, in_all) \
  {PathId::id, name, PathFamily::family, PathClock::clock, emitter_of_##emitter, in_all},
    ISOTRACE_PATHS(ISOTRACE_PATH_ROW)
#undef ISOTRACE_PATH_ROW
};

}  // namespace

std::span<const PathInfo> path_infos() {
  return kPaths;
}

const PathInfo& path_info(PathId id) {
  for (const PathInfo& p : kPaths)
    if (p.id == id) return p;
  throw std::logic_error("path outside the ISOTRACE_PATHS table");
}

std::string path_name(PathId id) {
  return std::string(path_info(id).name);
}

std::optional<PathId> parse_path_id(std::string_view name) {
  for (const PathInfo& p : kPaths)
    if (p.name == name) return p.id;
  return std::nullopt;
}

std::vector<std::string> path_names() {
  std::vector<std::string> out;
  for (const PathInfo& p : kPaths) out.emplace_back(p.name);
  return out;
}

std::string path_name_list() {
  std::string out;
  for (const PathInfo& p : kPaths) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

std::string_view name_of(PathFamily family) {
  switch (family) {
    case PathFamily::host:
      return "host";
    case PathFamily::gl:
      return "GL";
    case PathFamily::cuda:
      return "CUDA";
  }
  return "?";
}

std::string_view name_of(PathClock clock) {
  switch (clock) {
    case PathClock::host_timer:
      return "host timer";
    case PathClock::gl_timestamps:
      return "GL timestamp queries";
    case PathClock::cuda_events:
      return "CUDA events";
  }
  return "?";
}

}  // namespace isotrace
