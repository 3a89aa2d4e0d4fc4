// `isotrace bench` as a library: the matrix of (scene, path, interval test, refiner, step,
// size), one row per cell with its frame-time statistics and the diff of its frame against a
// baseline path at the same configuration. bench_output.h writes the rows as CSV and JSON,
// poster_table.h as the poster's table.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/path.h"
#include "common/scene/scene.h"
#include "common/stats/distribution.h"
#include "compare/harness/comparison.h"
#include "compare/harness/frame_diff.h"
#include "compare/harness/path_selection.h"

namespace isotrace {

struct BenchSpec {
  std::vector<std::string> scenes;  // scene files
  std::vector<std::string> paths{"all"};
  // Each list empty: the scene's own value, one entry.
  std::vector<std::string> tests, refiners;
  // (test, refiner) pairs benchmarked beyond tests x refiners (the poster: taylor with the
  // refiners other than bisection and ridders).
  std::vector<std::pair<std::string, std::string>> extra_methods;
  std::vector<double> steps;
  std::vector<ImageSize> sizes;
  RenderRequest request{2, 10};
  PathOptions path_options;
  // The path every row is diffed against, rendered at the same configuration. Empty: cpu when
  // it can run here, else the first path that can. Named but unable to run: isotrace::Error.
  std::string baseline;
  AccuracyHook accuracy;  // extra columns per row; empty: none
  PathRegistry registry;
  std::ostream* log = nullptr;  // paths that cannot run, failures, the baseline chosen
  // Called after each row with (rows done, rows in all, what the row was).
  std::function<void(size_t done, size_t total, const std::string& row)> progress;
};

struct BenchRow {
  std::string scene, scene_path, path, device;
  std::string cuda_math;  // "fast-math on|off" for cuda rows, else empty
  std::string gl_work_group;  // "8x8" (--gl-workgroup) for glsl-compute rows, else empty
  std::string specialize;     // "runtime" or "constants" (--specialize) for GPU rows, else empty
  std::string test, refine;
  double step = 0;
  int width = 0, height = 0;
  int warmup = 0, frames = 0;
  stats::Distribution gpu_ms, wall_ms;  // n == 0 when the row failed
  // Non-empty when the GPU clock does not bracket this path's work (gpu_clock.h): the GPU
  // figures and the fps are then "n/a" in the tables, empty in the CSV, null in the JSON.
  std::string gpu_time_na;
  // Frames per second from the GPU time, 1000 / ms per frame, then their mean and sample
  // standard deviation: what the poster's table gives. NaN when the row has no positive time.
  double fps_mean = 0, fps_std = 0;
  // Mean of the frame's `steps` channel: function evaluations a pixel cost. The price of a
  // configuration that does not depend on the device or on the machine's load.
  double evals_per_pixel = 0;
  double splits_per_pixel = 0;  // the mean of Frame::splits: bracket-search bisections
  std::string baseline;                    // the path diffed against
  std::optional<FrameDiff> diff;           // missing when the baseline could not render this cell
  std::map<std::string, double> accuracy;  // the accuracy hook's columns
  std::string error;  // non-empty: this cell failed (its figures are empty); the others ran

  bool ok() const { return error.empty(); }
  std::string configuration() const { return test + " + " + refine; }
};

struct BenchResult {
  std::vector<BenchRow> rows;  // scene, then test, refiner, step, size, then path
  std::vector<SkippedPath> skipped;
  // Cells whose test does not apply to the scene's surfaces (descartes on a non-polynomial):
  // "blobby: descartes: <why>". Left out of a matrix of several cells; a bench with no cell
  // left is refused as the test's own error.
  std::vector<std::string> refused;
  std::string baseline;
  RenderRequest request;
  PathOptions path_options;
};

// Every scene is loaded and every configuration planned before anything renders, so a bad
// scene or option is an isotrace::Error before the first frame. Paths are made once and
// reused across rows (a GL context or CUDA module is not rebuilt per row).
BenchResult run_bench_matrix(const BenchSpec& spec);

// "1920x1080" -> {1920, 1080}; isotrace::Error naming `key` otherwise.
ImageSize parse_image_size(const std::string& text, const std::string& key = "--sizes");

// The mean of Frame::steps over the frame's pixels; NaN for an empty frame.
double evaluations_per_pixel(const Frame& frame);

// The mean of Frame::splits over the frame's pixels; NaN for an empty frame.
double splits_per_pixel(const Frame& frame);

// fps statistics of one row's GPU times (mean, std), as BenchRow documents them.
void fps_of(const std::vector<double>& gpu_ms, double& mean, double& std);

// The poster's experiment: its three scenes (three-spheres, torus, blobby under `scene_dir`)
// x every interval test (the poster's sign and taylor, and those added since) x bisection |
// ridders, each scene at its own step. A test that does not apply to a scene (descartes on
// blobby) is left out and listed in BenchResult::refused.
BenchSpec poster_spec(const std::string& scene_dir);

}  // namespace isotrace
