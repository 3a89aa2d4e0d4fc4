#include "compare/report/bench_input.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "common/error.h"
#include "common/path_ids.h"
#include "common/size_text.h"

namespace isotrace {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reads keys of one JSON object, naming the file and the key's path in every error.
class Reader {
 public:
  Reader(const json& j, std::string file, std::string where)
      : j_(j), file_(std::move(file)), where_(std::move(where)) {}

  const json& at(const char* key) const {
    if (!j_.is_object() || !j_.contains(key)) fail(key, "missing");
    return j_.at(key);
  }
  bool has(const char* key) const {
    return j_.is_object() && j_.contains(key) && !j_.at(key).is_null();
  }
  Reader child(const char* key) const { return Reader(at(key), file_, path(key)); }
  Reader element(const json& e, size_t i) const {
    return Reader(e, file_, where_ + "[" + std::to_string(i) + "]");
  }

  // null (what json_number writes for NaN) reads back as NaN.
  double number(const char* key) const {
    const json& v = at(key);
    if (v.is_null()) return kNaN;
    if (!v.is_number()) fail(key, "not a number");
    return v.get<double>();
  }
  template <class Int>
  Int whole(const char* key) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail(key, "not a whole number");
    return v.get<Int>();
  }
  std::string text(const char* key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "not a string");
    return v.get<std::string>();
  }
  std::string text_or(const char* key, std::string fallback) const {
    return has(key) ? text(key) : fallback;
  }
  bool flag(const char* key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "not true or false");
    return v.get<bool>();
  }
  const json& array(const char* key) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "not an array");
    return v;
  }

  [[noreturn]] void fail(const char* key, const std::string& what) const {
    throw Error("not a bench JSON of this isotrace: " + what, {file_}, path(key));
  }

 private:
  std::string path(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
  const json& j_;
  std::string file_, where_;
};

stats::Distribution distribution(const Reader& r) {
  stats::Distribution d;
  d.n = r.whole<size_t>("n");
  d.mean = r.number("mean");
  d.std = r.number("std");
  d.cv = r.number("cv");
  d.min = r.number("min");
  d.p25 = r.number("p25");
  d.p50 = r.number("p50");
  d.p75 = r.number("p75");
  d.p95 = r.number("p95");
  d.p99 = r.number("p99");
  d.max = r.number("max");
  d.outliers = r.whole<size_t>("outliers");
  d.far_outliers = r.whole<size_t>("far_outliers");
  if (r.has("histogram")) {
    const Reader h = r.child("histogram");
    for (const json& e : h.array("edges"))
      d.histogram.edges.push_back(e.is_null() ? kNaN : e.get<double>());
    for (const json& c : h.array("counts")) d.histogram.counts.push_back(c.get<size_t>());
  }
  return d;
}

FrameDiff frame_diff(const Reader& r) {
  FrameDiff d;
  d.width = r.whole<int>("width");
  d.height = r.whole<int>("height");
  d.pixels = r.whole<size_t>("pixels");
  d.options.colour_threshold = r.number("colour_threshold");
  d.rgb_rmse = r.number("rgb_rmse");
  const json& psnr = r.at("psnr_db");
  d.psnr_db = psnr.is_string() ? std::numeric_limits<double>::infinity() : r.number("psnr_db");
  d.rgb_max_abs = r.number("rgb_max_abs");
  d.over_threshold = r.whole<size_t>("over_threshold");
  d.over_threshold_share = r.number("over_threshold_share");
  d.hits_a = r.whole<size_t>("hits_a");
  d.hits_b = r.whole<size_t>("hits_b");
  d.common_hits = r.whole<size_t>("common_hits");
  d.only_a = r.whole<size_t>("only_a");
  d.only_b = r.whole<size_t>("only_b");
  d.hit_mismatches = r.whole<size_t>("hit_mismatches");
  d.hit_mismatch_share = r.number("hit_mismatch_share");
  d.invalid_mismatches = r.whole<size_t>("invalid_mismatches");
  d.abs_dz = distribution(r.child("abs_dz"));
  d.normal_angle_deg = distribution(r.child("normal_angle_deg"));
  const auto set = parse_channel_set(r.text("channel_set"));
  if (!set) r.fail("channel_set", "not a channel set (full, display, depth)");
  d.channel_set = *set;
  const json& channels = r.array("channels");
  for (size_t i = 0; i < channels.size(); ++i) {
    const Reader c = r.element(channels[i], i);
    d.channels.push_back(
        {c.text("channel"), c.whole<size_t>("pixels"), c.number("mean_abs"), c.number("max_abs")});
  }
  return d;
}

OpTally tally(const Reader& r) {
  return {r.number("fp32"), r.number("sfu")};
}

FrameWork work(const Reader& r) {
  FrameWork w;
  w.pixels = r.number("pixels");
  w.evaluations = r.number("evaluations");
  w.hits = r.number("hits");
  w.per_pixel = tally(r.child("per_pixel"));
  w.per_evaluation = tally(r.child("per_evaluation"));
  // Files written before the samples were counted apart price every evaluation at f.
  w.per_sample = r.has("per_sample") ? tally(r.child("per_sample")) : w.per_evaluation;
  if (r.has("samples")) w.samples = r.number("samples");
  w.per_hit = tally(r.child("per_hit"));
  w.total = {r.number("fp32_ops"), r.number("sfu_ops")};
  w.bytes_written = r.number("bytes_written");
  // Files written before the lockstep figures have none: read as no divergence counted.
  if (r.has("warp_tile")) {
    const auto tile = parse_width_x_height(r.text("warp_tile"), 1, kWarpLanes);
    if (!tile) r.fail("warp_tile", "not WIDTHxHEIGHT");
    std::tie(w.tile.width, w.tile.height) = *tile;
    w.warp_lanes = r.number("warp_lanes");
    w.lockstep_evaluations = r.number("lockstep_evaluations");
    w.lockstep_others =
        r.has("lockstep_others") ? r.number("lockstep_others") : w.lockstep_evaluations;
    if (r.has("lockstep_samples")) w.lockstep_samples = r.number("lockstep_samples");
    w.lockstep_hits = r.number("lockstep_hits");
    w.lockstep_total = tally(r.child("lockstep"));
  }
  return w;
}

DevicePeaks peaks(const Reader& r) {
  DevicePeaks p;
  p.name = r.text("name");
  p.ordinal = r.whole<int>("ordinal");
  const std::string cc = r.text("compute_capability");
  if (std::sscanf(cc.c_str(), "%d.%d", &p.cc_major, &p.cc_minor) != 2)
    r.fail("compute_capability", "not MAJOR.MINOR");
  p.sm_count = r.whole<int>("sm_count");
  p.sm_clock_khz = r.number("sm_clock_khz");
  p.memory_clock_khz = r.number("memory_clock_khz");
  p.memory_bus_bits = r.whole<int>("memory_bus_bits");
  p.per_sm = {r.whole<int>("fp32_lanes_per_sm"), r.whole<int>("sfu_per_sm")};
  return p;
}

BenchRow row(const Reader& r) {
  BenchRow row;
  row.cell = r.whole<size_t>("cell");
  row.scene = r.text("scene");
  row.scene_path = r.text("scene_path");
  row.path = r.text("path");
  row.device = r.text("device");
  row.cuda_math = r.text("cuda_math");
  row.gl_work_group = r.text("gl_work_group");
  row.cuda_block = r.text_or("cuda_block", row.path == path_name(PathId::cuda) ? "8x8" : "");
  row.specialize = r.text("specialize");
  row.precision = r.text("precision");
  row.frame = r.text("frame");
  row.channels = r.text("channels");
  row.test = r.text("test");
  row.refine = r.text("refine");
  row.step = r.number("step");
  row.width = r.whole<int>("width");
  row.height = r.whole<int>("height");
  // Files written before --samples have no such key: one ray per pixel.
  row.samples = r.has("samples") ? r.whole<int>("samples") : 1;
  row.warmup = r.whole<int>("warmup");
  row.frames = r.whole<int>("frames");
  row.baseline = r.text("baseline");
  for (const auto& [k, v] : r.at("accuracy").items())
    row.accuracy[k] = v.is_null() ? kNaN : v.get<double>();
  row.fps_mean = row.fps_std = row.evals_per_pixel = row.splits_per_pixel = kNaN;
  row.back_to_back_ms = row.empty_kernel_ms = kNaN;
  if (r.has("error")) {
    row.error = r.text("error");
    return row;
  }
  row.gpu_ms = distribution(r.child("gpu_ms"));
  row.gpu_time_na = r.text_or("gpu_time_na", "");
  row.wall_ms = distribution(r.child("wall_ms"));
  row.fps_mean = r.child("fps").number("mean");
  row.fps_std = r.child("fps").number("std");
  row.evals_per_pixel = r.number("evals_per_pixel");
  row.splits_per_pixel = r.number("splits_per_pixel");
  if (r.has("diff")) row.diff = frame_diff(r.child("diff"));
  if (r.has("work")) row.work = work(r.child("work"));
  if (r.has("floor")) {
    const Reader f = r.child("floor");
    row.floor = WorkFloor{};
    row.floor->fp32_ms = f.number("fp32_ms");
    row.floor->sfu_ms = f.number("sfu_ms");
    row.floor->bytes_ms = f.number("bytes_ms");
    row.floor->floor_ms = f.number("floor_ms");
    row.floor->binds = f.text("binds");
    row.percent_of_floor = f.number("percent_of_floor");
    row.percent_of_lockstep_floor = kNaN;
    if (f.has("lockstep_floor_ms")) {
      row.floor->lockstep_ms = f.number("lockstep_floor_ms");
      row.floor->lockstep_binds = f.text("lockstep_binds");
      row.percent_of_lockstep_floor = f.number("percent_of_lockstep_floor");
    }
  }
  if (r.has("peaks")) row.peaks = peaks(r.child("peaks"));
  row.floor_na = r.text_or("floor_na", "");
  row.back_to_back_ms = r.number("back_to_back_ms");
  row.empty_kernel_ms = r.number("empty_kernel_ms");
  for (const auto& [k, v] : r.at("kernel").items()) row.kernel[k] = v.get<std::string>();
  return row;
}

}  // namespace

BenchResult bench_result_from_json(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("not JSON: ") + e.what(), {file});
  }
  try {
    const Reader r(doc, file, "");
    BenchResult result;
    result.baseline = r.text("baseline");
    // Files written before the bench said why its baseline was the baseline.
    result.baseline_from = r.text_or("baseline_from", "");
    const Reader request = r.child("request");
    result.request.warmup = request.whole<int>("warmup");
    result.request.frames = request.whole<int>("frames");
    result.path_options.gl = request.text("gl");
    const auto math = codegen::parse_cuda_math(request.text("cuda_math"));
    if (!math) request.fail("cuda_math", "not a cuda math mode (precise, fmad, fast)");
    result.path_options.cuda_math = *math;
    // Files written before --cuda-libm inlined every function (now outline is the default).
    const auto libm = codegen::parse_cuda_libm(request.text_or("cuda_libm", "inline"));
    if (!libm) request.fail("cuda_libm", "not a cuda libm placement (inline, outline)");
    result.path_options.cuda_libm = *libm;
    // Files written before --cuda-occupancy left the registers to ptxas.
    result.path_options.cuda_occupancy =
        request.has("cuda_occupancy") ? request.whole<int>("cuda_occupancy") : 0;
    if (result.path_options.cuda_occupancy < 0 ||
        result.path_options.cuda_occupancy > codegen::kMaxCudaOccupancyWarps)
      request.fail("cuda_occupancy", "not a number of warps from 0 to " +
                                         std::to_string(codegen::kMaxCudaOccupancyWarps));
    const auto precision = codegen::parse_precision(request.text("precision"));
    if (!precision) request.fail("precision", "not a precision (float, double)");
    result.path_options.precision = *precision;
    result.path_options.arch = request.text("arch");
    result.path_options.gl_workgroup = request.text("gl_workgroup");
    // Files written before --cuda-block ran the 8 x 8 block.
    result.path_options.cuda_block = request.text_or("cuda_block", "8x8");
    result.path_options.device = request.whole<int>("device");
    const auto specialize = codegen::parse_specialization(request.text("specialize"));
    if (!specialize) request.fail("specialize", "not a specialisation policy");
    result.path_options.specialize = *specialize;
    const auto channels = parse_channel_set(request.text("channels"));
    if (!channels) request.fail("channels", "not a channel set (full, display, depth)");
    result.path_options.channels = *channels;
    const json& unavailable = r.array("unavailable");
    for (size_t i = 0; i < unavailable.size(); ++i) {
      const Reader s = r.element(unavailable[i], i);
      result.skipped.push_back({s.text("path"), s.text("reason"), s.flag("failed")});
    }
    for (const json& line : r.array("refused")) result.refused.push_back(line.get<std::string>());
    result.poster = r.flag("poster");
    const Reader matrix = r.child("matrix");
    result.matrix_cells = matrix.whole<size_t>("cells");
    result.matrix_key = matrix.text("key");
    if (r.has("shard")) {
      const Reader s = r.child("shard");
      result.shard = Shard{s.whole<int>("index"), s.whole<int>("count")};
    }
    const Reader p = r.child("peaks");
    if (p.has("n/a"))
      result.peaks.why_not = p.text("n/a");
    else
      result.peaks.peaks = peaks(p);
    const json& rows = r.array("rows");
    for (size_t i = 0; i < rows.size(); ++i)
      result.rows.push_back(row(Reader(rows[i], file, "rows[" + std::to_string(i) + "]")));
    return result;
  } catch (const json::exception& e) {
    throw Error(std::string("not a bench JSON of this isotrace: ") + e.what(), {file});
  }
}

BenchResult read_bench_json(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error("no such file (a slice's .json)", {file});
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot be read", {file});
  std::ostringstream text;
  text << in.rdbuf();
  return bench_result_from_json(text.str(), file);
}

}  // namespace isotrace
