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
#include "compare/harness/counted_work.h"
#include "compare/harness/frame_diff.h"
#include "compare/harness/path_selection.h"

namespace isotrace {

// One slice of a bench matrix (`bench --shard i/n`): cell c of the matrix, in the order of the
// rows, belongs to slice (c mod n) + 1, so that every slice gets a share of each scene and size.
struct Shard {
  int index = 1;  // 1 .. count
  int count = 1;
};

// "2/4" -> {2, 4}; isotrace::Error naming `key` for anything but whole numbers 1 <= i <= n.
Shard parse_shard(const std::string& text, const std::string& key = "--shard");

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
  // Rays per pixel (--samples 1,4): a matrix dimension beside sizes; empty: each scene's
  // image.samples.
  std::vector<int> samples;
  RenderRequest request{2, 10};
  PathOptions path_options;
  // The scalars to march in (--precisions float,double): the matrix runs once per entry, its
  // rows in that order, each row saying which. Empty: path_options.precision alone.
  std::vector<codegen::Precision> precisions;
  std::string frame;  // "local" | "global" (--frame); empty: each scene's march.frame
  // The path every row is diffed against, rendered at the same configuration. Empty: the first
  // of `paths` that can run here, so that no path renders that was not asked for (the cpu path
  // at 1920x1080 costs minutes on a GPU host). Named but unable to run: isotrace::Error.
  std::string baseline;
  AccuracyHook accuracy;  // extra columns per row; empty: none
  PathRegistry registry;
  std::ostream* log = nullptr;  // paths that cannot run, failures, the baseline chosen
  std::optional<Shard> shard;   // run this slice of the matrix only
  // Called after each row with (rows done, rows in all, what the row was).
  std::function<void(size_t done, size_t total, const std::string& row)> progress;
};

// The frame metadata of a cuda kernel's ptxas resources that a bench row keeps.
inline constexpr const char* kKernelResourceKeys[] = {"cuda.registers", "cuda.stack_bytes",
                                                      "cuda.spill_bytes", "cuda.occupancy"};

struct BenchRow {
  size_t cell = 0;  // the cell's place in the whole matrix (of every slice), for bench-merge
  std::string scene, scene_path, path, device;
  std::string cuda_math;      // "math precise|fmad|fast" (--cuda-math) for cuda rows, else empty
  std::string gl_work_group;  // "8x8" (--gl-workgroup) for glsl-compute rows, else empty
  std::string cuda_block;     // "8x8" (--cuda-block) for cuda rows, else empty
  std::string specialize;     // "runtime" or "constants" (--specialize) for GPU rows, else empty
  std::string precision;      // "float" or "double" (--precision): the scalar the path marched in
  std::string frame;          // "local" or "global" (--frame, march.frame)
  // "full", "display" or "depth" (--channels): what the path wrote and the row timed; one set
  // for every row of a bench, so the rows compare like with like.
  std::string channels;
  std::string test, refine;
  double step = 0;
  int width = 0, height = 0;
  int samples = 1;  // rays per pixel (image.samples, --samples)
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
  // Beside the per-frame GPU time: the frames back to back between one pair of events or
  // timestamps, per frame, and an empty kernel over the same grid timed as a frame is (the
  // launch and event overhead inside gpu_ms). NaN where the path has neither (cpu, glsl's
  // empty kernel).
  double back_to_back_ms = 0, empty_kernel_ms = 0;
  // What ptxas gave the cuda row's kernel, as its frame's metadata says: "cuda.registers",
  // "cuda.stack_bytes", "cuda.spill_bytes", "cuda.occupancy". Empty for other paths.
  std::map<std::string, std::string> kernel;
  std::string baseline;                    // the path diffed against
  std::optional<FrameDiff> diff;           // missing when the baseline could not render this cell
  std::map<std::string, double> accuracy;  // the accuracy hook's columns
  // The work the row's frame counted (counted_work.h); missing when the row failed.
  std::optional<FrameWork> work;
  // The floor on the card of BenchResult::peaks, and the share of it the GPU p50 reaches (NaN
  // where the GPU time means nothing); missing, with floor_na saying why, for a row that did not
  // run on that card (cpu, llvmpipe) or when no card's peaks are known.
  std::optional<WorkFloor> floor;
  std::optional<DevicePeaks> peaks;  // the card the floor is of
  double percent_of_floor = 0;
  // The share of WorkFloor::lockstep_ms: the floor once the counted frame's divergence in
  // warps is paid (counted_work.h); what it misses is neither arithmetic nor divergence.
  double percent_of_lockstep_floor = 0;
  std::string floor_na;
  std::string error;  // non-empty: this cell failed (its figures are empty); the others ran

  bool ok() const { return error.empty(); }
  std::string configuration() const { return test + " + " + refine; }
  // "1920x1080", or "1920x1080, 4 samples" where a pixel takes several rays.
  std::string size_label() const {
    std::string s = std::to_string(width) + "x" + std::to_string(height);
    if (samples > 1) s += ", " + std::to_string(samples) + " samples";
    return s;
  }
};

struct BenchResult {
  std::vector<BenchRow> rows;  // scene, then test, refiner, step, size, then path
  std::vector<SkippedPath> skipped;
  // Cells whose test does not apply to the scene's surfaces (descartes on a non-polynomial):
  // "blobby: descartes: <why>". Left out of a matrix of several cells; a bench with no cell
  // left is refused as the test's own error.
  std::vector<std::string> refused;
  std::string baseline;
  // Why it is the baseline: kBaselineNamed or kBaselineFirstPath; empty in files written before
  // the bench said.
  std::string baseline_from;
  RenderRequest request;
  PathOptions path_options;
  DevicePeaksOrWhy peaks;  // the card of --device, for the rows' floors
  bool poster = false;     // the poster's experiment (its Markdown is the poster's table)
  // A slice's place (bench --shard), the matrix's cell count and a key of everything that
  // defines the matrix (cells, paths asked for, frames, path options, baseline, whether the
  // accuracy columns are on): slices of one
  // matrix share the key, and bench-merge refuses slices that do not.
  std::optional<Shard> shard;
  size_t matrix_cells = 0;
  std::string matrix_key;
};

// BenchResult::baseline_from: named by --baseline, or the default.
inline constexpr const char* kBaselineNamed = "--baseline";
inline constexpr const char* kBaselineFirstPath = "the first of --paths";

// "glsl-compute (the first of --paths)": the baseline and why, as the summary and reports say it.
std::string baseline_text(const BenchResult& result);

// Whether a row ran on the card `peaks` describes: a cuda row names it, a GL row on it gives
// its renderer as the name and the bus ("NVIDIA H100 80GB HBM3/PCIe/SSE2"). Empty when it did,
// else why the row has no floor.
std::string floor_not_applicable(const BenchRow& row, const DevicePeaksOrWhy& peaks);

// Fills the row's work, floor and percentage from its frame, which `plan` rendered.
// `frame` carries the counters and Z; the bytes are those of `channels`; the warp tile is the
// row's block or work group's (warp_tile_of_block); `samples`, when given, is the same path's
// counting frame of the plan (count_frame_work).
void add_floor(BenchRow& row, const Plan& plan, const Frame& frame, ChannelSet channels,
               const DevicePeaksOrWhy& peaks, const Frame* samples = nullptr);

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
