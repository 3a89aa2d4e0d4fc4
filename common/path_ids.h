// The paths (docs/design.md "Paths"), one row each: the name used on the command line and in
// reports, the family of machinery it runs on, the clock that times its frames, and the program
// it runs (none for the host paths, else the code generator's target). Every consumer (the CLI,
// the reports, bench, the viewer) reads names and properties from this table; the probes and
// factories that need shader_path/ and cuda_path/ sit beside it one layer up, in
// compare/paths/path_table.cpp. A new path is a new row here plus its probe and factory there.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/codegen/target.h"

// X(id, name, family, clock, emitter, in_all)
//   in_all: part of `--paths all`. The certified reference is not: it takes seconds a frame and
//   exists to give the error figures, so it runs only when named.
#define ISOTRACE_PATHS(X)                                                \
  X(cpu, "cpu", host, host_timer, none, true)                            \
  X(glsl, "glsl", gl, gl_timestamps, glsl_fragment, true)                \
  X(glsl_compute, "glsl-compute", gl, gl_timestamps, glsl_compute, true) \
  X(cuda, "cuda", cuda, cuda_events, cuda_kernel, true)                  \
  X(reference, "reference", host, host_timer, none, false)

namespace isotrace {

enum class PathId : int {
#define ISOTRACE_PATH_ENUM(id, name, family, clock, emitter, in_all) id,
  ISOTRACE_PATHS(ISOTRACE_PATH_ENUM)
#undef ISOTRACE_PATH_ENUM
};

// What a path runs on: the host's own code, a GL context, or the CUDA driver.
enum class PathFamily { host, gl, cuda };
// What times its frames.
enum class PathClock { host_timer, gl_timestamps, cuda_events };

struct PathInfo {
  PathId id;
  std::string_view name;  // "glsl-compute"
  PathFamily family;
  PathClock clock;
  std::optional<codegen::Target> emitter;  // the generated program it runs; none on the host
  bool in_all;                             // part of `--paths all`
};

// Every row, in report order.
std::span<const PathInfo> path_infos();
const PathInfo& path_info(PathId id);
std::string path_name(PathId id);
std::optional<PathId> parse_path_id(std::string_view name);
// Every name, in report order ("cpu", "glsl", ...), and the same joined by ", " for messages.
std::vector<std::string> path_names();
std::string path_name_list();

std::string_view name_of(PathFamily family);  // "host", "GL", "CUDA"
std::string_view name_of(PathClock clock);    // "host timer", "GL timestamp queries", ...

}  // namespace isotrace
