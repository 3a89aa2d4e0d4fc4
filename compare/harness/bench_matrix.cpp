#include "compare/harness/bench_matrix.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <tuple>

#include "common/codegen/program.h"
#include "common/image/frame_channels.h"
#include "common/march/method_names.h"
#include "common/path_ids.h"
#include "common/scene/scene_loader.h"
#include "common/size_text.h"
#include "compare/harness/device_notes.h"
#include "compare/harness/gpu_clock.h"

namespace isotrace {
namespace {

struct Cell {
  size_t scene = 0;
  Plan plan;
  std::string label;  // "torus taylor+ridders step 0.3 320x180"
};

template <class T>
std::vector<std::optional<T>> or_keep(const std::vector<T>& values) {
  std::vector<std::optional<T>> out(values.begin(), values.end());
  if (out.empty()) out.push_back(std::nullopt);
  return out;
}

std::vector<Cell> plan_cells(const BenchSpec& spec, std::vector<std::string>& refused) {
  std::vector<Scene> scenes;
  for (const std::string& file : spec.scenes) scenes.push_back(load_scene(file));
  // Each scene compiled once under its own test: whether another test applies is a property
  // of the compiled surfaces (test_refusal), not of the test the scene names.
  std::vector<Plan> compiled;
  for (const Scene& scene : scenes) compiled.push_back(make_plan(scene));
  // The tests x refiners, then the pairs named beyond them.
  std::vector<std::pair<std::optional<std::string>, std::optional<std::string>>> methods;
  for (const auto& test : or_keep(spec.tests))
    for (const auto& refine : or_keep(spec.refiners)) methods.emplace_back(test, refine);
  for (const auto& [test, refine] : spec.extra_methods) methods.emplace_back(test, refine);
  std::optional<Error> first_refusal;
  std::vector<Cell> cells;
  for (size_t s = 0; s < scenes.size(); ++s)
    for (const auto& [test, refine] : methods)
      for (const auto& step : or_keep(spec.steps))
        for (const auto& size : or_keep(spec.sizes))
          for (const auto& samples : or_keep(spec.samples)) {
            Overrides o;
            if (test) o.test = *test;
            if (refine) o.refine = *refine;
            o.frame = spec.frame;
            if (step) o.step = *step;
            if (size) o.width = size->width, o.height = size->height;
            if (samples) o.samples = *samples;
            Scene scene = scenes[s];
            apply_overrides(scene, o);
            if (std::optional<Error> refused_by =
                    test_refusal_error(scene.march.test, compiled[s])) {
              if (!first_refusal) first_refusal = refused_by;
              const std::string line = scene.name + ": " + std::string(name_of(scene.march.test)) +
                                       " left out: " + refused_by->message();
              if (std::find(refused.begin(), refused.end(), line) == refused.end())
                refused.push_back(line);
              continue;
            }
            Cell cell{s, make_plan(scene), ""};
            const auto opts = cell.plan.options();
            cell.label = cell.plan.scene_name + " " + opts.at("march.test") + "+" +
                         opts.at("march.refine") + " step " + opts.at("march.step") + " " +
                         opts.at("image.width") + "x" + opts.at("image.height");
            if (cell.plan.image.samples > 1)
              cell.label += " samples " + std::to_string(cell.plan.image.samples);
            cells.push_back(std::move(cell));
          }
  if (cells.empty() && first_refusal) throw *first_refusal;
  return cells;
}

// Sets the result's baseline and why. Only a path asked for renders: the one --baseline names,
// else the first of --paths that can run.
void choose_baseline(const BenchSpec& spec, const PathSelection& selection, BenchResult& result) {
  if (!spec.baseline.empty()) {
    if (auto why = spec.registry.unavailable(spec.baseline, spec.path_options))
      throw Error("the baseline path cannot run here: " + spec.baseline + ": " + *why, {},
                  "--baseline");
    result.baseline = spec.baseline;
    result.baseline_from = kBaselineNamed;
    return;
  }
  result.baseline = selection.runnable.front().path;
  result.baseline_from = kBaselineFirstPath;
}

// Why the path named `name` cannot run `plan` in the options' precision (its generated program
// lacks something there: common/codegen/program.h, precision_refusal), or nullopt.
std::optional<std::string> precision_refusal_of(const std::string& name, const Plan& plan,
                                                const PathOptions& options) {
  const std::optional<PathId> id = parse_path_id(name);
  if (!id) return std::nullopt;
  const std::optional<codegen::Target> target = path_info(*id).emitter;
  if (!target) return std::nullopt;
  return codegen::precision_refusal(plan, *target, options.precision);
}

BenchRow row_of(const Cell& cell, const std::string& path, const RenderRequest& request) {
  BenchRow row;
  const auto opts = cell.plan.options();
  row.scene = cell.plan.scene_name;
  row.scene_path = cell.plan.scene_path;
  row.path = path;
  row.test = opts.at("march.test");
  row.refine = opts.at("march.refine");
  row.frame = opts.at("march.frame");
  row.step = cell.plan.march.step;
  row.width = cell.plan.image.width;
  row.height = cell.plan.image.height;
  row.samples = cell.plan.image.samples;
  row.warmup = request.warmup;
  row.frames = request.frames;
  row.fps_mean = row.fps_std = row.evals_per_pixel = row.splits_per_pixel = row.back_to_back_ms =
      row.empty_kernel_ms = std::numeric_limits<double>::quiet_NaN();
  return row;
}

// FNV-1a of everything that decides which rows a matrix has and how they were made: slices of
// one matrix have the same key, and a slice run with another option does not.
std::string matrix_key_of(const BenchSpec& spec, const std::vector<Cell>& cells,
                          const std::vector<std::string>& refused) {
  std::string text;
  for (const Cell& c : cells) text += c.label + "|" + c.plan.scene_path + "\n";
  for (const std::string& r : refused) text += "refused " + r + "\n";
  for (const std::string& p : spec.paths) text += "path " + p + "\n";
  const PathOptions& o = spec.path_options;
  text += "baseline " + spec.baseline + "\nframes " + std::to_string(spec.request.warmup) + " " +
          std::to_string(spec.request.frames) + "\ngl " + o.gl + " " + o.gl_workgroup + "\ncuda " +
          std::string(codegen::name_of(o.cuda_math)) + " " + o.arch + " " + o.cuda_block +
          " libm " + std::string(codegen::name_of(o.cuda_libm)) +
          // Only when asked for, so that the keys of runs without it stay what they were.
          (o.cuda_occupancy > 0 ? " occupancy " + std::to_string(o.cuda_occupancy) : "") +
          "\nprecision " + std::string(codegen::name_of(o.precision)) + "\nframe " + spec.frame +
          "\nspecialize " + std::string(codegen::name_of(o.specialize)) + "\nchannels " +
          std::string(name_of(o.channels)) + "\naccuracy " + (spec.accuracy ? "on" : "off") + "\n";
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// Paths made on first use and kept for the whole matrix.
class LivePaths {
 public:
  LivePaths(const BenchSpec& spec, BenchResult& result) : spec_(spec), result_(result) {}

  Path* get(const std::string& name) { return get(name, name, spec_.path_options); }

  // The same path writing --channels full, for the counters a smaller set does not write
  // (kept apart, under its own key, so the timed path is left as it was made).
  Path* get_full(const std::string& name) {
    PathOptions full = spec_.path_options;
    full.channels = ChannelSet::full;
    return get(name + " (full channels, for the counts)", name, full);
  }

  // The same path counting the interval test's samples alone in its steps
  // (PathOptions::count_samples_only): the floor's count of samples (counted_work.h).
  Path* get_sample_counter(const std::string& name) {
    PathOptions counting = spec_.path_options;
    counting.channels = ChannelSet::full;
    counting.count_samples_only = true;
    return get(name + " (counting samples, for the floor)", name, counting);
  }

 private:
  Path* get(const std::string& key, const std::string& name, const PathOptions& options) {
    auto it = paths_.find(key);
    if (it != paths_.end()) return it->second.get();
    std::unique_ptr<Path> made;
    try {
      made = spec_.registry.make(name, options);
    } catch (const Error& e) {
      SkippedPath failed{name, e.format(), true};
      if (spec_.log) *spec_.log << skipped_line(failed) << "\n";
      result_.skipped.push_back(failed);
    }
    return (paths_[key] = std::move(made)).get();
  }

  const BenchSpec& spec_;
  BenchResult& result_;
  std::map<std::string, std::unique_ptr<Path>> paths_;
};

}  // namespace

Shard parse_shard(const std::string& text, const std::string& key) {
  const size_t slash = text.find('/');
  auto whole = [](const std::string& s, int& out) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      return false;
    out = std::stoi(s);
    return true;
  };
  Shard shard;
  if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.index < 1 ||
      shard.index > shard.count)
    throw Error("expected i/n, the i-th of n slices with 1 <= i <= n (2/4), got '" + text + "'", {},
                key);
  return shard;
}

ImageSize parse_image_size(const std::string& text, const std::string& key) {
  const auto size = parse_width_x_height(text);
  if (!size || size->first <= 0 || size->second <= 0)
    throw Error("expected WIDTHxHEIGHT with positive integers, got '" + text + "'", {}, key);
  return {size->first, size->second};
}

void fps_of(const std::vector<double>& gpu_ms, double& mean, double& std) {
  std::vector<double> fps;
  for (double ms : gpu_ms)
    if (std::isfinite(ms) && ms > 0) fps.push_back(1000.0 / ms);
  mean = std = std::numeric_limits<double>::quiet_NaN();
  if (fps.empty()) return;
  const stats::Distribution d = stats::summarize(fps);
  mean = d.mean;
  std = d.std;
}

double evaluations_per_pixel(const Frame& frame) {
  if (frame.steps.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (std::uint32_t n : frame.steps) sum += double(n);
  return sum / double(frame.steps.size());
}

double splits_per_pixel(const Frame& frame) {
  if (frame.splits.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (std::uint32_t n : frame.splits) sum += double(n);
  return sum / double(frame.splits.size());
}

std::string baseline_text(const BenchResult& result) {
  return result.baseline_from.empty() ? result.baseline
                                      : result.baseline + " (" + result.baseline_from + ")";
}

std::string floor_not_applicable(const BenchRow& row, const DevicePeaksOrWhy& peaks) {
  if (!peaks.peaks) return peaks.why_not;
  const std::string& card = peaks.peaks->name;
  if (row.device.rfind(card, 0) == 0) return "";
  return row.path + " ran on " + row.device + ", not on " + card + " (whose peaks are known)";
}

WarpTile warp_tile_of_row(const BenchRow& row) {
  // The group the row's frame says it ran ("16x8"); the fragment shader has none, and NVIDIA
  // does not say how it packs pixel quads into a warp: 8 x 4 (eight 2 x 2 quads) is taken, as
  // for the cpu path, whose rows say what its steps would cost a warp of the compute paths.
  const std::string& group = row.path == path_name(PathId::glsl_compute) ? row.gl_work_group
                             : row.path == path_name(PathId::cuda)       ? row.cuda_block
                                                                         : std::string();
  const auto size = parse_group_size(group);
  return warp_tile_of_block(size ? size->first : codegen::ProgramOptions{}.group_x);
}

void add_floor(BenchRow& row, const Plan& plan, const Frame& counted, ChannelSet channels,
               const DevicePeaksOrWhy& peaks, const Frame* samples) {
  row.work = count_frame_work(plan, counted, channels, warp_tile_of_row(row), samples);
  row.floor_na = floor_not_applicable(row, peaks);
  if (!row.floor_na.empty()) return;
  row.peaks = peaks.peaks;
  row.floor = floor_of(*row.work, *peaks.peaks);
  const bool timed = row.gpu_time_na.empty();
  row.percent_of_floor = timed ? percent_of_floor(*row.floor, row.gpu_ms.p50)
                               : std::numeric_limits<double>::quiet_NaN();
  row.percent_of_lockstep_floor = timed ? percent_of_lockstep_floor(*row.floor, row.gpu_ms.p50)
                                        : std::numeric_limits<double>::quiet_NaN();
}

BenchSpec poster_spec(const std::string& scene_dir) {
  BenchSpec spec;
  for (const char* name : {"three-spheres", "torus", "blobby"})
    spec.scenes.push_back(scene_dir + "/" + name + ".toml");
  spec.tests = interval_test_names();
  spec.refiners = {"bisection", "ridders"};
  // The other refiners with the poster's own test only: each with every test would make the
  // poster 100 configurations a path instead of 49, and a refiner does the same work whatever
  // test found its bracket (tests/hard/refiner_comparison_test.cpp, docs/pareto/*-refiners).
  for (const std::string& refine : refiner_names())
    if (refine != "bisection" && refine != "ridders")
      spec.extra_methods.emplace_back("taylor", refine);
  return spec;
}

namespace {

BenchResult run_one_precision(const BenchSpec& spec);

}  // namespace

BenchResult run_bench_matrix(const BenchSpec& spec) {
  if (spec.precisions.size() <= 1) {
    BenchSpec one = spec;
    if (!spec.precisions.empty()) one.path_options.precision = spec.precisions.front();
    return run_one_precision(one);
  }
  // A slice names cells of one matrix; the matrices of several precisions would share their
  // cell numbers, so a sharded sweep runs one precision per job (--precision).
  if (spec.shard)
    throw Error("--shard takes one precision: run each of --precisions as its own sharded sweep",
                {}, "--shard");
  // One matrix per precision, rows appended in the order asked. A path that cannot run one
  // precision is listed as skipped for it, and a cell a path's program lacks something for in
  // it (GLSL in double: a transcendental function, an interval test) as refused; only a precision
  // with no path at all stops the bench.
  BenchResult all;
  for (codegen::Precision p : spec.precisions) {
    BenchSpec one = spec;
    one.precisions.clear();
    one.path_options.precision = p;
    BenchResult r = run_one_precision(one);
    if (all.rows.empty() && all.skipped.empty()) {
      all.refused = r.refused;
      all.baseline = r.baseline;
      all.baseline_from = r.baseline_from;
      all.request = r.request;
      all.path_options = r.path_options;
    }
    for (BenchRow& row : r.rows) all.rows.push_back(std::move(row));
    for (std::string& line : r.refused)
      if (std::find(all.refused.begin(), all.refused.end(), line) == all.refused.end())
        all.refused.push_back(std::move(line));
    for (SkippedPath& s : r.skipped) {
      const bool listed = std::any_of(all.skipped.begin(), all.skipped.end(), [&](const auto& o) {
        return o.path == s.path && o.reason == s.reason;
      });
      if (!listed) all.skipped.push_back(std::move(s));
    }
  }
  return all;
}

namespace {

BenchResult run_one_precision(const BenchSpec& spec) {
  if (spec.scenes.empty()) throw Error("no scene to benchmark", {}, "scenes");
  if (spec.request.frames < 1) throw Error("--frames must be at least 1", {}, "--frames");
  BenchResult result;
  const std::vector<Cell> cells = plan_cells(spec, result.refused);
  result.matrix_cells = cells.size();
  result.matrix_key = matrix_key_of(spec, cells, result.refused);
  result.shard = spec.shard;
  if (spec.shard && size_t(spec.shard->count) > cells.size())
    throw Error("--shard " + std::to_string(spec.shard->index) + "/" +
                    std::to_string(spec.shard->count) + ": the matrix has " +
                    std::to_string(cells.size()) + " cells, so at most " +
                    std::to_string(cells.size()) + " slices",
                {}, "--shard");
  // The cells of this slice: every cell of the matrix keeps its index, so that slices merge
  // back into the unsliced order.
  std::vector<size_t> slice;
  for (size_t c = 0; c < cells.size(); ++c)
    if (!spec.shard || int(c % size_t(spec.shard->count)) == spec.shard->index - 1)
      slice.push_back(c);
  if (spec.log)
    for (const std::string& line : result.refused) *spec.log << line << "\n";

  result.request = spec.request;
  result.path_options = spec.path_options;
  result.peaks = spec.registry.device_peaks
                     ? spec.registry.device_peaks(spec.path_options)
                     : DevicePeaksOrWhy{std::nullopt, "no card's peaks are known to this run"};
  const PathSelection selection =
      select_paths(spec.paths, spec.path_options, spec.registry, /*unique=*/true);
  result.skipped = selection.unavailable;
  if (spec.log)
    for (const SkippedPath& s : result.skipped) *spec.log << skipped_line(s) << "\n";
  if (selection.runnable.empty()) throw Error("no path can run here", {}, "--paths");
  choose_baseline(spec, selection, result);
  if (spec.log) *spec.log << "baseline: " << baseline_text(result) << "\n";

  // The baseline renders first in each cell, so its frame is at hand for the others' diffs.
  std::vector<std::string> order;
  bool baseline_is_row = false;
  for (const PathChoice& c : selection.runnable) baseline_is_row |= c.path == result.baseline;
  if (baseline_is_row) order.push_back(result.baseline);
  for (const PathChoice& c : selection.runnable)
    if (c.path != result.baseline) order.push_back(c.path);

  // Cells render grouped by geometry (scene, then size), so that everything that depends only
  // on the geometry -- the accuracy hook's reference above all, seconds per frame -- is
  // computed once per (scene, size) and serves every test, refiner and step row while it is
  // the newest. The rows still come out in the documented order.
  std::vector<size_t> render_order = slice;
  std::stable_sort(render_order.begin(), render_order.end(), [&](size_t a, size_t b) {
    const Plan &pa = cells[a].plan, &pb = cells[b].plan;
    return std::tuple(cells[a].scene, pa.image.width, pa.image.height) <
           std::tuple(cells[b].scene, pb.image.width, pb.image.height);
  });

  LivePaths live(spec, result);
  std::vector<std::vector<BenchRow>> rows_of_cell(cells.size());
  const size_t total = slice.size() * order.size();
  size_t done = 0;
  for (size_t c : render_order) {
    const Cell& cell = cells[c];
    std::optional<Frame> baseline_frame;
    if (!baseline_is_row) {
      if (Path* p = live.get(result.baseline)) {
        try {
          baseline_frame = p->render(cell.plan, RenderRequest{0, 1}).frame;
        } catch (const Error& e) {
          if (spec.log) *spec.log << cell.label << ": baseline failed: " << e.format() << "\n";
        }
      }
    }
    for (const std::string& name : order) {
      // What a path lacks in this precision for this cell (GLSL in double: sin, the interval
      // test) is a refusal listed once, as a test's is, not a failed row.
      if (std::optional<std::string> why =
              precision_refusal_of(name, cell.plan, spec.path_options)) {
        const std::string line = cell.plan.scene_name + ": " + name + " " +
                                 std::string(codegen::name_of(spec.path_options.precision)) +
                                 " left out: " + *why;
        if (std::find(result.refused.begin(), result.refused.end(), line) == result.refused.end()) {
          result.refused.push_back(line);
          if (spec.log) *spec.log << line << "\n";
        }
        ++done;
        continue;
      }
      Path* path = live.get(name);
      if (!path) {
        ++done;
        continue;
      }
      BenchRow row = row_of(cell, name, spec.request);
      row.cell = c;
      row.device = path->device();
      row.gpu_time_na = gpu_time_not_meaningful(name, row.device);
      row.baseline = result.baseline;
      try {
        RenderRequest request = spec.request;
        request.overheads = true;
        RenderResult r = path->render(cell.plan, request);
        if (row.gpu_time_na.empty()) {
          row.back_to_back_ms = r.times.back_to_back_ms;
          row.empty_kernel_ms = r.times.empty_kernel_ms;
        }
        for (const char* key : kKernelResourceKeys)
          if (auto k = r.frame.metadata.find(key); k != r.frame.metadata.end())
            row.kernel[key] = k->second;
        row.cuda_math = cuda_math_mode(r.frame.metadata);
        row.specialize = specialization_of(r.frame.metadata);
        if (auto p = r.frame.metadata.find("precision"); p != r.frame.metadata.end())
          row.precision = p->second;
        if (auto g = r.frame.metadata.find("gl.work_group"); g != r.frame.metadata.end())
          row.gl_work_group = g->second;
        if (auto b = r.frame.metadata.find("cuda.block"); b != r.frame.metadata.end())
          row.cuda_block = b->second;
        row.channels = std::string(name_of(channel_set_of(r.frame)));
        row.gpu_ms = stats::summarize(r.times.gpu_ms);
        row.wall_ms = stats::summarize(r.times.wall_ms);
        if (row.gpu_time_na.empty()) fps_of(r.times.gpu_ms, row.fps_mean, row.fps_std);
        // A display or depth frame carries no counters: the work is counted from one full
        // frame of the same path and cell, untimed; the bytes are the set's own.
        const ChannelSet set = spec.path_options.channels;
        std::optional<Frame> full_frame;
        if (set != ChannelSet::full)
          if (Path* counter = live.get_full(name))
            full_frame = counter->render(cell.plan, RenderRequest{0, 1}).frame;
        const Frame& counted = full_frame ? *full_frame : r.frame;
        // Where the test samples with f and df/dt, a sample costs more than the other
        // evaluations: one more frame, counting the samples alone, says how many there were.
        // (Elsewhere every evaluation is priced at f either way.) The reference marches no
        // test of the plan's.
        std::optional<Frame> sample_frame;
        if (counted.has_counts() && cell.plan.samples_df_dt() &&
            name != path_name(PathId::reference))
          if (Path* counter = live.get_sample_counter(name)) {
            sample_frame = counter->render(cell.plan, RenderRequest{0, 1}).frame;
            // A path that does not say its steps are samples did not count them: its row
            // prices every evaluation at f, as before, and its samples read null.
            if (!sample_frame->counts_samples()) sample_frame.reset();
          }
        if (counted.has_counts()) {
          row.evals_per_pixel = evaluations_per_pixel(counted);
          row.splits_per_pixel = splits_per_pixel(counted);
          add_floor(row, cell.plan, counted, set, result.peaks,
                    sample_frame ? &*sample_frame : nullptr);
        }
        if (name == result.baseline) baseline_frame = r.frame;
        if (baseline_frame) row.diff = diff_frames(r.frame, *baseline_frame);
        if (spec.accuracy) row.accuracy = spec.accuracy(cell.plan, r.frame);
      } catch (const Error& e) {
        row.error = e.format();
        row.gpu_ms = row.wall_ms = stats::Distribution{};
        if (spec.log) *spec.log << cell.label << " " << name << ": failed: " << row.error << "\n";
      }
      rows_of_cell[c].push_back(std::move(row));
      if (spec.progress) spec.progress(++done, total, cell.label + " " + name);
    }
  }
  for (auto& rows : rows_of_cell)
    for (BenchRow& row : rows) result.rows.push_back(std::move(row));
  return result;
}

}  // namespace

}  // namespace isotrace
