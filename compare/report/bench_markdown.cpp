#include "compare/report/bench_markdown.h"

#include <sstream>

#include "compare/harness/device_notes.h"
#include "compare/report/build_info.h"
#include "compare/report/floor_markdown.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/markdown_table.h"
#include "compare/report/number_text.h"

namespace isotrace {
namespace {

std::string figure(const BenchRow& r, const char* field) {
  auto it = r.accuracy.find(field);
  return it == r.accuracy.end() ? "-" : sig_cell(it->second);
}

// Every text of a row is escaped (markdown_escape.h): a merged bench reads its rows from slice
// files, so a scene, a path, a device or an error can be anyone's text.
std::string path_section(const BenchResult& result, const std::string& path) {
  MarkdownTable t({"scene", "configuration", "step", "size", "GPU p50 ms", "GPU p95 ms",
                   "wall p50 ms", "wall p95 ms", "mean fps", "evaluations per pixel",
                   "hit mismatches vs " + markdown_text(result.baseline),
                   "wrong pixels vs reference", "|dt| p99", "invalid shaded"},
                  "llrlrrrrrrrrrr");
  std::string device, na;
  for (const BenchRow& r : result.rows) {
    if (r.path != path) continue;
    device = markdown_text(r.device);
    if (!r.gpu_time_na.empty()) na = markdown_text(r.gpu_time_na);
    const std::string size = r.size_label();
    if (!r.ok()) {
      t.add({markdown_text(r.scene), markdown_text(r.configuration()), sig(r.step), size,
             "failed: " + markdown_text(r.error), "-", "-", "-", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    const bool gpu = r.gpu_time_na.empty();
    auto gpu_ms = [&](double v) { return gpu ? fixed(v, 3) : std::string("n/a"); };
    t.add({markdown_text(r.scene), markdown_text(r.configuration()), sig(r.step), size,
           gpu_ms(r.gpu_ms.p50), gpu_ms(r.gpu_ms.p95), fixed(r.wall_ms.p50, 3),
           fixed(r.wall_ms.p95, 3), gpu ? fixed(r.fps_mean, 1) : "n/a", fixed(r.evals_per_pixel, 1),
           !r.diff               ? "-"
           : r.diff->has_depth() ? std::to_string(r.diff->hit_mismatches)
                                 : "n/a",
           figure(r, "wrong_pixels"), figure(r, "dt.p99"), figure(r, "invalid_shaded")});
  }
  std::string out = "## " + markdown_text(path) + " on " + device + "\n\n";
  if (!na.empty()) out += "GPU time and fps n/a: " + na + ".\n\n";
  return out + t.str() + "\n";
}

}  // namespace

std::string bench_markdown(const BenchResult& result, const std::string& date) {
  std::vector<std::string> paths;
  std::vector<DeviceRun> devices;
  for (const BenchRow& r : result.rows) {
    bool seen = false;
    for (const auto& p : paths) seen |= p == r.path;
    if (!seen) paths.push_back(r.path), devices.push_back({r.path, markdown_text(r.device)});
  }
  std::ostringstream md;
  md << "# isotrace bench\n\n"
     << result.rows.size() << " rows; " << result.request.frames << " frames timed after "
     << result.request.warmup << " warm-up frames per row; GPU programs specialised on "
     << codegen::name_of(result.path_options.specialize) << "; marched in "
     << codegen::name_of(result.path_options.precision) << "; channels "
     << name_of(result.path_options.channels) << "; cuda math "
     << codegen::name_of(result.path_options.cuda_math) << ", libm "
     << codegen::name_of(result.path_options.cuda_libm) << ", occupancy "
     << cuda_occupancy_text(result.path_options.cuda_occupancy) << ". " << date << ", isotrace "
     << isotrace_version() << " (git " << isotrace_git_hash() << ").\n\n"
     << "Times are medians (p50) and 95th percentiles in ms per frame; fps = 1000 / GPU ms, "
        "mean over the frames. Evaluations per pixel: calls of f a pixel cost on average, the "
        "same on every device. Wrong pixels: missed, false, early or wrong roots against the "
        "certified reference; |dt| in scene units over the correct hits; invalid shaded must "
        "be 0. Hit mismatches are against the baseline, "
     << baseline_text(result) << ".\n\n";
  if (const std::string note = hopper_note(devices); !note.empty())
    md << "> **Note.** " << note << "\n\n";
  for (const std::string& p : paths) md << path_section(result, p);
  md << floor_markdown(result);
  if (!result.skipped.empty()) {
    md << "Not run:\n\n";
    for (const SkippedPath& s : result.skipped)
      md << "- " << markdown_text(skipped_line(s)) << "\n";
    md << "\n";
  }
  return md.str();
}

}  // namespace isotrace
