// Which paths a comparison or a benchmark runs: a `--paths` list resolved against the registry
// (compare/paths.h) into the runnable ones and the ones that cannot run here, each with its
// one-line reason. Nothing here builds a path; the registry is a value so that tests can stand
// in a path that is always unavailable or one that fails while rendering.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compare/paths.h"

namespace isotrace {

struct PathRegistry {
  std::function<std::vector<std::string>()> known = known_paths;
  std::function<std::optional<std::string>(const std::string&, const PathOptions&)> unavailable =
      unavailable_reason;
  std::function<std::unique_ptr<Path>(const std::string&, const PathOptions&)> make = make_path;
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

// `requested` names paths, or holds "all": every known path that can run here except
// `reference`, which is a certified solver for accuracy figures (issue 7), seconds a frame,
// not a path to time frame after frame; name it to run it. Under "all", known paths that
// cannot run are listed as unavailable so that a report says what this machine lacks. A name
// given twice runs twice (a run-to-run check); `unique` drops the repeats instead.
PathSelection select_paths(const std::vector<std::string>& requested, const PathOptions& options,
                           const PathRegistry& registry = {}, bool unique = false);

// "cuda: unavailable (libcuda.so.1 not found)": the one line a skipped path is reported in.
std::string skipped_line(const SkippedPath& skipped);

}  // namespace isotrace
