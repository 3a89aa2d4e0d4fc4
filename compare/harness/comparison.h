// `isotrace compare` as a library (after NVIDIA FLIP: the library does the work): the same Plan
// through each path, every frame timed, the last frame of each kept, and every pair of paths
// diffed and timed against each other. Writing report.json, report.md and the pictures is
// compare_report.h's job; this unit only measures.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/path.h"
#include "common/plan.h"
#include "common/stats/bootstrap.h"
#include "common/stats/distribution.h"
#include "compare/harness/frame_diff.h"
#include "compare/harness/path_selection.h"

namespace isotrace {

// The accuracy hook: figures of one path's frame against the certified reference, by stable name
// (compare/accuracy.h's accuracy_fields(measure_accuracy(...))). The harness calls it once per
// path run and prints whatever it returns as columns; it knows nothing of their meaning, so
// that the accuracy unit can grow without touching the reports.
using AccuracyHook =
    std::function<std::map<std::string, double>(const Plan& plan, const Frame& frame)>;

struct PathRun {
  std::string label;    // unique in the comparison (PathChoice::label); names its files
  std::string path;     // "cpu", "glsl", ...
  std::string device;   // Path::device()
  RenderResult result;  // the last measured frame and every measured frame's times
  stats::Distribution gpu_ms, wall_ms;
  // Non-empty when the GPU clock does not bracket this path's work (gpu_clock.h): its GPU
  // figures are then shown as "n/a" with this reason, the wall time in their place.
  std::string gpu_time_na;
  size_t hit_pixels = 0;                   // 0 under --channels display, which has no hit mask
  size_t invalid_pixels = 0;               // pixels whose ray met at least one invalid root
  std::map<std::string, double> accuracy;  // empty unless CompareSpec::accuracy is set
};

struct PairComparison {
  size_t a = 0, b = 0;  // indexes into Comparison::runs, a < b
  FrameDiff diff;       // a against b
  // median(a) / median(b): "a takes ratio times as long as b". Missing (with the reason in
  // ratio_note) when a sample cannot give one, e.g. a median of 0 ms.
  std::optional<stats::RatioEstimate> gpu_ratio, wall_ratio;
  std::string ratio_note;
  // Non-empty (and gpu_ratio missing) when either path's GPU time means nothing: the path's
  // label and gpu_time_na. The wall-time ratio is the one to read then.
  std::string gpu_ratio_na;
};

struct CompareSpec {
  std::vector<std::string> paths{"all"};
  RenderRequest request{3, 20};
  PathOptions path_options;
  AccuracyHook accuracy;  // empty: no accuracy columns
  PathRegistry registry;
  std::ostream* log = nullptr;  // one line per path that cannot run, as soon as it is known
  // Called before each path renders and once at the end (paths done, paths in all, which).
  std::function<void(size_t done, size_t total, const std::string& what)> progress;
};

struct Comparison {
  Plan plan;
  RenderRequest request;
  PathOptions path_options;
  std::vector<PathRun> runs;          // the paths that rendered, in the order asked for
  std::vector<SkippedPath> skipped;   // unavailable ones first, then those that failed
  std::vector<PairComparison> pairs;  // every pair of runs, (0,1), (0,2), ..., (1,2), ...
};

// Renders `plan` through every runnable path of spec.paths. A path that cannot run or throws
// while rendering is skipped with its reason and the others carry on; isotrace::Error only
// when no path rendered at all.
Comparison run_comparison(const Plan& plan, const CompareSpec& spec);

// Counts of the hit pixels and of the pixels with invalid roots in a frame; 0 for a channel
// set without Z (display) or without the invalid counter (display, depth).
size_t count_hits(const Frame& frame);
size_t count_invalid(const Frame& frame);

}  // namespace isotrace
