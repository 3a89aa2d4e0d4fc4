#include "compare/report/bench_output.h"

#include <cmath>
#include <filesystem>

#include <set>
#include <sstream>

#include "compare/report/build_info.h"
#include "compare/report/csv_cell.h"
#include "compare/report/json_figures.h"
#include "compare/report/number_text.h"
#include "compare/report/text_file.h"

namespace isotrace {
namespace {

const std::vector<std::string> kFloorColumns = {"fp32_ops",
                                                "sfu_ops",
                                                "bytes_written",
                                                "peak_fp32_tops",
                                                "peak_sfu_tops",
                                                "peak_gb_s",
                                                "floor_fp32_ms",
                                                "floor_sfu_ms",
                                                "floor_bytes_ms",
                                                "floor_ms",
                                                "floor_binds",
                                                "percent_of_floor",
                                                "warp_tile",
                                                "lane_efficiency",
                                                "lockstep_floor_ms",
                                                "lockstep_binds",
                                                "percent_of_lockstep_floor",
                                                "floor_na",
                                                "back_to_back_ms",
                                                "empty_kernel_ms",
                                                "registers",
                                                "stack_bytes",
                                                "spill_bytes",
                                                "occupancy",
                                                "sample_share"};

std::string kernel_field(const BenchRow& r, const char* key) {
  auto it = r.kernel.find(key);
  return it == r.kernel.end() ? "" : csv_text(it->second);
}

std::set<std::string> accuracy_keys(const BenchResult& result) {
  std::set<std::string> keys;
  for (const BenchRow& r : result.rows)
    for (const auto& kv : r.accuracy) keys.insert(kv.first);
  return keys;
}

// The counted work, the card's peaks and the floor (counted_work.h), in the order of
// kFloorColumns; empty where the row has no work (it failed) or no floor (floor_na says why).
// The texts among them pass csv_text(): a merged bench reads them from slice files.
std::vector<std::string> floor_cells(const BenchRow& r) {
  std::vector<std::string> cells(kFloorColumns.size());
  if (!r.ok() || !r.work) return cells;
  cells[0] = sig(r.work->total.fp32);
  cells[1] = sig(r.work->total.sfu);
  cells[2] = sig(r.work->bytes_written);
  if (r.floor && r.peaks) {
    cells[3] = sig(r.peaks->fp32_ops_per_s() / 1e12);
    cells[4] = sig(r.peaks->sfu_ops_per_s() / 1e12);
    cells[5] = sig(r.peaks->bytes_per_s() / 1e9);
    cells[6] = sig(r.floor->fp32_ms);
    cells[7] = sig(r.floor->sfu_ms);
    cells[8] = sig(r.floor->bytes_ms);
    cells[9] = sig(r.floor->floor_ms);
    cells[10] = csv_text(r.floor->binds);
    cells[11] = sig(r.percent_of_floor);
  }
  // The warps' divergence is the frame's, known with or without a card; its floor is not.
  if (r.work->warp_lanes > 0) {
    cells[12] = r.work->tile.label();
    cells[13] = sig(r.work->lane_efficiency());
  }
  if (r.floor && r.peaks) {
    cells[14] = sig(r.floor->lockstep_ms);
    cells[15] = csv_text(r.floor->lockstep_binds);
    cells[16] = sig(r.percent_of_lockstep_floor);
  }
  cells[17] = csv_text(r.floor_na);
  cells[18] = sig(r.back_to_back_ms);
  cells[19] = sig(r.empty_kernel_ms);
  for (size_t k = 0; k < std::size(kKernelResourceKeys); ++k)
    cells[20 + k] = kernel_field(r, kKernelResourceKeys[k]);
  // The samples' share of the evaluations, where a counting frame told them apart.
  if (std::isfinite(r.work->sample_share())) cells[24] = sig(r.work->sample_share());
  return cells;
}

// Text cells pass csv_text() (csv_cell.h): the scene's name is the user's, and a merged bench
// reads every text from slice files. Numbers are the tool's and are left as they are.
std::vector<std::string> csv_cells(const BenchRow& r) {
  const bool ok = r.ok();
  auto num = [&](double v) { return ok ? sig(v) : std::string(); };
  // GPU figures of a clock that does not bracket the work are left empty (gpu_clock.h).
  auto gpu_num = [&](double v) { return r.gpu_time_na.empty() ? num(v) : std::string(); };
  const bool diffed = ok && r.diff;
  std::vector<std::string> cells = {
      csv_text(r.scene),
      csv_text(r.path),
      csv_text(r.device),
      csv_text(r.test),
      csv_text(r.refine),
      sig(r.step),
      std::to_string(r.width),
      std::to_string(r.height),
      std::to_string(r.samples),
      std::to_string(r.warmup),
      std::to_string(r.frames),
      csv_text(r.cuda_math),
      csv_text(r.gl_work_group),
      csv_text(r.cuda_block),
      csv_text(r.specialize),
      csv_text(r.precision),
      csv_text(r.frame),
      csv_text(r.channels),
      ok ? std::to_string(r.gpu_ms.n) : "",
      gpu_num(r.gpu_ms.mean),
      gpu_num(r.gpu_ms.std),
      gpu_num(r.gpu_ms.p50),
      gpu_num(r.gpu_ms.p95),
      ok ? std::to_string(r.wall_ms.n) : "",
      num(r.wall_ms.mean),
      num(r.wall_ms.std),
      num(r.wall_ms.p50),
      num(r.wall_ms.p95),
      gpu_num(r.fps_mean),
      gpu_num(r.fps_std),
      num(r.evals_per_pixel),
      num(r.splits_per_pixel),
      csv_text(r.baseline),
      diffed ? (r.diff->has_depth() ? std::to_string(r.diff->hit_mismatches) : "n/a") : "",
      diffed ? (r.diff->has_depth() ? sig(r.diff->abs_dz.p50) : "n/a") : "",
      diffed
          ? (r.diff->has_colour() ? psnr_text(r.diff->psnr_db, r.diff->colour_identical()) : "n/a")
          : "",
      diffed ? (r.diff->has_colour() ? sig(r.diff->rgb_rmse) : "n/a") : ""};
  const std::vector<std::string> floor = floor_cells(r);
  cells.insert(cells.end(), floor.begin(), floor.end());
  cells.push_back(csv_text(r.gpu_time_na));
  cells.push_back(csv_text(r.error));
  return cells;
}

nlohmann::json json_tally(const OpTally& t) {
  return {{"fp32", json_number(t.fp32)}, {"sfu", json_number(t.sfu)}};
}

nlohmann::json json_work(const FrameWork& w) {
  return {{"pixels", w.pixels},
          {"evaluations", w.evaluations},
          {"samples", json_number(w.samples)},
          {"hits", w.hits},
          {"per_pixel", json_tally(w.per_pixel)},
          {"per_evaluation", json_tally(w.per_evaluation)},
          {"per_sample", json_tally(w.per_sample)},
          {"per_hit", json_tally(w.per_hit)},
          {"fp32_ops", json_number(w.total.fp32)},
          {"sfu_ops", json_number(w.total.sfu)},
          {"bytes_written", json_number(w.bytes_written)},
          {"warp_tile", w.tile.label()},
          {"warp_lanes", w.warp_lanes},
          {"lockstep_evaluations", w.lockstep_evaluations},
          {"lockstep_samples", w.lockstep_samples},
          {"lockstep_others", w.lockstep_others},
          {"lockstep_hits", w.lockstep_hits},
          {"lockstep", json_tally(w.lockstep_total)},
          {"lane_efficiency", json_number(w.lane_efficiency())}};
}

nlohmann::json json_floor(const WorkFloor& f, double percent, double percent_lockstep) {
  return {{"fp32_ms", json_number(f.fp32_ms)},
          {"sfu_ms", json_number(f.sfu_ms)},
          {"bytes_ms", json_number(f.bytes_ms)},
          {"floor_ms", json_number(f.floor_ms)},
          {"binds", f.binds},
          {"percent_of_floor", json_number(percent)},
          {"lockstep_floor_ms", json_number(f.lockstep_ms)},
          {"lockstep_binds", f.lockstep_binds},
          {"percent_of_lockstep_floor", json_number(percent_lockstep)}};
}

nlohmann::json json_peaks(const DevicePeaks& p) {
  return {{"name", p.name},
          {"ordinal", p.ordinal},
          {"compute_capability", std::to_string(p.cc_major) + "." + std::to_string(p.cc_minor)},
          {"sm_count", p.sm_count},
          {"sm_clock_khz", p.sm_clock_khz},
          {"memory_clock_khz", p.memory_clock_khz},
          {"memory_bus_bits", p.memory_bus_bits},
          {"fp32_lanes_per_sm", p.per_sm.fp32_lanes},
          {"sfu_per_sm", p.per_sm.sfu},
          {"fp32_ops_per_s", p.fp32_ops_per_s()},
          {"sfu_ops_per_s", p.sfu_ops_per_s()},
          {"bytes_per_s", p.bytes_per_s()},
          {"source", kPeaksSource}};
}

}  // namespace

const std::vector<std::string>& bench_csv_columns() {
  const std::vector<std::string> columns = {
      "scene",         "path",           "device",          "test",
      "refine",        "step",           "width",           "height",
      "samples",       "warmup",         "frames",          "cuda_math",
      "gl_work_group", "cuda_block",     "specialize",      "precision",
      "frame",         "channels",       "gpu_n",           "gpu_mean_ms",
      "gpu_std_ms",    "gpu_p50_ms",     "gpu_p95_ms",      "wall_n",
      "wall_mean_ms",  "wall_std_ms",    "wall_p50_ms",     "wall_p95_ms",
      "fps_mean",      "fps_std",        "evals_per_pixel", "splits_per_pixel",
      "baseline",      "hit_mismatches", "median_abs_dz",   "psnr_db",
      "rgb_rmse"};
  static const std::vector<std::string> all = [&columns] {
    std::vector<std::string> c = columns;
    c.insert(c.end(), kFloorColumns.begin(), kFloorColumns.end());
    c.push_back("gpu_time_na");
    c.push_back("error");
    return c;
  }();
  return all;
}

std::string bench_csv(const BenchResult& result) {
  const std::set<std::string> keys = accuracy_keys(result);
  std::ostringstream csv;
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) csv << (i ? "," : "") << csv_field(cells[i]);
    csv << "\n";
  };
  std::vector<std::string> header = bench_csv_columns();
  for (const std::string& k : keys) header.push_back("acc." + k);
  line(header);
  for (const BenchRow& r : result.rows) {
    std::vector<std::string> cells = csv_cells(r);
    for (const std::string& k : keys) {
      auto it = r.accuracy.find(k);
      cells.push_back(it == r.accuracy.end() ? "" : sig(it->second));
    }
    line(cells);
  }
  return csv.str();
}

std::string bench_json(const BenchResult& result, const std::string& date) {
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchRow& r : result.rows) {
    nlohmann::json accuracy = nlohmann::json::object();
    for (const auto& [k, v] : r.accuracy) accuracy[k] = json_number(v);
    nlohmann::json j = {
        {"cell", r.cell},
        {"scene", r.scene},
        {"scene_path", r.scene_path},
        {"path", r.path},
        {"device", r.device},
        {"cuda_math", r.cuda_math},
        {"gl_work_group", r.gl_work_group},
        {"cuda_block", r.cuda_block},
        {"specialize", r.specialize},
        {"precision", r.precision},
        {"frame", r.frame},
        {"channels", r.channels},
        {"test", r.test},
        {"refine", r.refine},
        {"step", r.step},
        {"width", r.width},
        {"height", r.height},
        {"samples", r.samples},
        {"warmup", r.warmup},
        {"frames", r.frames},
        {"baseline", r.baseline},
        {"accuracy", accuracy},
    };
    if (r.ok()) {
      j["gpu_ms"] = json_distribution(r.gpu_ms);
      if (!r.gpu_time_na.empty()) j["gpu_time_na"] = r.gpu_time_na;
      j["wall_ms"] = json_distribution(r.wall_ms);
      j["fps"] = {{"mean", json_number(r.fps_mean)}, {"std", json_number(r.fps_std)}};
      j["evals_per_pixel"] = json_number(r.evals_per_pixel);
      j["splits_per_pixel"] = json_number(r.splits_per_pixel);
      j["diff"] = r.diff ? json_diff(*r.diff) : nlohmann::json(nullptr);
      if (r.work) j["work"] = json_work(*r.work);
      j["floor"] = r.floor ? json_floor(*r.floor, r.percent_of_floor, r.percent_of_lockstep_floor)
                           : nlohmann::json(nullptr);
      if (r.peaks) j["peaks"] = json_peaks(*r.peaks);
      if (!r.floor_na.empty()) j["floor_na"] = r.floor_na;
      j["back_to_back_ms"] = json_number(r.back_to_back_ms);
      j["empty_kernel_ms"] = json_number(r.empty_kernel_ms);
      j["kernel"] = r.kernel;
    } else {
      j["error"] = r.error;
    }
    rows.push_back(std::move(j));
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPath& s : result.skipped)
    skipped.push_back({{"path", s.path}, {"reason", s.reason}, {"failed", s.failed}});
  const nlohmann::json doc = {
      {"isotrace", json_build()},
      {"date", date},
      {"baseline", result.baseline},
      {"baseline_from", result.baseline_from},
      {"request",
       {{"warmup", result.request.warmup},
        {"frames", result.request.frames},
        {"gl", result.path_options.gl},
        {"cuda_math", codegen::name_of(result.path_options.cuda_math)},
        {"cuda_libm", codegen::name_of(result.path_options.cuda_libm)},
        {"cuda_occupancy", result.path_options.cuda_occupancy},
        {"precision", codegen::name_of(result.path_options.precision)},
        {"arch", result.path_options.arch},
        {"gl_workgroup", result.path_options.gl_workgroup},
        {"cuda_block", result.path_options.cuda_block},
        {"device", result.path_options.device},
        {"specialize", codegen::name_of(result.path_options.specialize)},
        {"channels", name_of(result.path_options.channels)}}},
      {"unavailable", skipped},
      {"refused", result.refused},
      {"poster", result.poster},
      {"matrix", {{"cells", result.matrix_cells}, {"key", result.matrix_key}}},
      {"shard", result.shard
                    ? nlohmann::json{{"index", result.shard->index}, {"count", result.shard->count}}
                    : nlohmann::json(nullptr)},
      {"peaks", result.peaks.peaks ? json_peaks(*result.peaks.peaks)
                                   : nlohmann::json{{"n/a", result.peaks.why_not}}},
      {"rows", rows},
  };
  return doc.dump(2) + "\n";
}

std::vector<std::string> write_bench_files(const BenchResult& result, const std::string& prefix) {
  const std::string csv = prefix + ".csv", json = prefix + ".json";
  write_text_file(csv, bench_csv(result));
  try {
    write_text_file(json, bench_json(result, utc_timestamp()));
  } catch (...) {
    // The two files are one result: a CSV without its JSON (a full disk between them) would
    // pass for a complete run.
    std::error_code ignored;
    std::filesystem::remove(csv, ignored);
    throw;
  }
  return {csv, json};
}

}  // namespace isotrace
