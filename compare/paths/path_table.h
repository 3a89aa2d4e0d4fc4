// The path table with what needs the GL and CUDA layers: for every row of common/path_ids.h,
// the probe that says in one line why the path cannot run here, and the factory that makes it.
// The CLI, bench and the viewer make paths through this table only.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/path.h"
#include "common/path_ids.h"
#include "compare/harness/path_options.h"
#include "compare/harness/path_selection.h"

namespace isotrace {

struct PathEntry {
  PathId id;
  // Why the path cannot run here (no GPU, no driver, no GL 4.5), or nullopt. Cheap: probes,
  // builds nothing, and remembers its answer.
  std::optional<std::string> (*unavailable)(const PathOptions& options);
  // Makes the path. Throws isotrace::Error (a bad option, a device that went away).
  std::unique_ptr<Path> (*make)(const PathOptions& options);
};

// One entry per row of ISOTRACE_PATHS, in the same order.
std::span<const PathEntry> path_entries();

// Every path name this build knows, in report order.
std::vector<std::string> known_paths();

// Why `name` cannot run here, or nullopt when it can; an unknown name gets the list of known ones.
std::optional<std::string> unavailable_reason(const std::string& name, const PathOptions& options);

// Makes the named path; throws isotrace::Error for an unknown or unavailable one.
std::unique_ptr<Path> make_path(const std::string& name, const PathOptions& options);

// The peaks of the card --device names (cuda_path/device_peaks_query.h), or why there are none.
DevicePeaksOrWhy device_peaks(const PathOptions& options);

// The registry the harness runs paths through: this table's probes and factories.
PathRegistry path_table_registry();

}  // namespace isotrace
