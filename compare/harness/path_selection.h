// Which paths a comparison or a benchmark runs: a `--paths` list resolved against a registry
// (the path table's, compare/paths/path_table.h, or a test's stand-ins) into the runnable ones
// and the ones that cannot run here, each with its one-line reason. Nothing here builds a path;
// the registry is a value so that tests can stand in a path that is always unavailable or one
// that fails while rendering.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/device/device_peaks.h"
#include "common/path.h"
#include "compare/harness/path_options.h"

namespace isotrace {

// Where the harness gets its paths. No defaults: the harness knows no path by itself (it links
// neither GL nor CUDA); the CLI passes path_table_registry(), tests pass stand-ins.
struct PathRegistry {
  std::function<std::vector<std::string>()> known;
  std::function<std::optional<std::string>(const std::string&, const PathOptions&)> unavailable;
  std::function<std::unique_ptr<Path>(const std::string&, const PathOptions&)> make;
  // The peaks of the card the GPU paths run on (--device), for the floor of every bench row;
  // empty: none known ("n/a" with that reason).
  std::function<DevicePeaksOrWhy(const PathOptions&)> device_peaks;
};

// A path that did not run: unavailable here (found before anything rendered), or failed while
// building or rendering (the reason is the Error's one line).
struct SkippedPath {
  std::string path;
  std::string reason;
  bool failed = false;  // false: unavailable here; true: it could run but threw
};

struct PathChoice {
  std::string label;  // unique within one run: the name, or "cpu-2" for a second "cpu"
  std::string path;   // the registry's name
};

struct PathSelection {
  std::vector<PathChoice> runnable;  // in the order asked for
  std::vector<SkippedPath> unavailable;
};

// "cpu, glsl" -> {"cpu", "glsl"}: split at commas, blanks trimmed, empty items dropped.
std::vector<std::string> split_list(const std::string& text);

// `requested` names paths, or holds "all": every known path that can run here and whose row
// of the path table (common/path_ids.h) is `in_all`. That leaves out `reference`, a certified
// solver for accuracy figures, seconds a frame, not a path to time frame after frame; name it
// to run it. Names the table does not know (a test's stand-ins) count as in `all`. Under
// "all", known paths that cannot run are listed as unavailable so that a report says what this
// machine lacks. A name the registry does not know is an isotrace::Error (key --paths) that
// lists the known ones. A name given twice runs twice (a run-to-run check); `unique` drops the
// repeats instead.
PathSelection select_paths(const std::vector<std::string>& requested, const PathOptions& options,
                           const PathRegistry& registry, bool unique = false);

// "cuda: unavailable (libcuda.so.1 not found)": the one line a skipped path is reported in.
std::string skipped_line(const SkippedPath& skipped);

}  // namespace isotrace
