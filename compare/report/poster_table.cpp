#include "compare/report/poster_table.h"

#include <set>
#include <sstream>

#include "compare/harness/accuracy_figures.h"
#include "compare/harness/device_notes.h"
#include "compare/report/floor_markdown.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/markdown_table.h"
#include "compare/report/number_text.h"

namespace isotrace {
namespace {

std::string sizes_of(const BenchResult& result) {
  std::set<std::string> sizes;
  for (const BenchRow& r : result.rows)
    sizes.insert(std::to_string(r.width) + "x" + std::to_string(r.height));
  std::string out;
  for (const auto& s : sizes) out += (out.empty() ? "" : ", ") + s;
  return out;
}

bool has_accuracy(const BenchResult& result) {
  for (const BenchRow& r : result.rows)
    if (!r.accuracy.empty()) return true;
  return false;
}

// The reference's figures the poster's table carries (the JSON and CSV carry all of them).
const char* const kPosterFigures[] = {"missed_roots",   "wrong_roots", "dt.median",
                                      "dt.p99",         "dt.max",      "invalid_flagged",
                                      "invalid_shaded", "uncertain"};

// Every text of a row is escaped (markdown_escape.h): a merged bench reads its rows from slice
// files, so a scene, a path, a device or an error can be anyone's text.
MarkdownTable path_table(const BenchResult& result, const std::string& path) {
  std::vector<std::string> header = {"scene",
                                     "configuration",
                                     "mean fps",
                                     "std fps",
                                     "GPU p50 ms",
                                     "GPU p95 ms",
                                     "wall p50 ms",
                                     "evaluations / pixel",
                                     "splits / pixel",
                                     "hit mismatches vs " + markdown_text(result.baseline),
                                     "median abs dZ vs " + markdown_text(result.baseline)};
  std::string align = "llrrrrrrrrr";
  const bool accuracy = has_accuracy(result);
  if (accuracy)
    for (const char* field : kPosterFigures) {
      header.push_back(find_accuracy_figure(field)->label);
      align += 'r';
    }
  MarkdownTable t(header, align);
  for (const BenchRow& r : result.rows) {
    if (r.path != path) continue;
    std::vector<std::string> cells;
    if (!r.ok()) {
      cells = {markdown_text(r.scene),
               markdown_text(r.configuration()),
               "failed",
               "-",
               "-",
               "-",
               "-",
               "-",
               "-",
               "-",
               markdown_text(r.error)};
    } else {
      const bool diffed = r.diff.has_value();
      // A GPU clock that does not bracket the work gives no frame rate (gpu_clock.h).
      const bool gpu = r.gpu_time_na.empty();
      cells = {markdown_text(r.scene),
               markdown_text(r.configuration()),
               gpu ? fixed(r.fps_mean, 1) : "n/a",
               gpu ? fixed(r.fps_std, 1) : "n/a",
               gpu ? fixed(r.gpu_ms.p50, 3) : "n/a",
               gpu ? fixed(r.gpu_ms.p95, 3) : "n/a",
               fixed(r.wall_ms.p50, 3),
               sig_cell(r.evals_per_pixel),
               sig_cell(r.splits_per_pixel),
               !diffed               ? "-"
               : r.diff->has_depth() ? std::to_string(r.diff->hit_mismatches)
                                     : "n/a",
               diffed ? sig_cell(r.diff->abs_dz.p50) : "-"};
    }
    if (accuracy)
      for (const char* field : kPosterFigures) {
        auto it = r.accuracy.find(field);
        cells.push_back(it == r.accuracy.end() ? "-" : sig_cell(it->second));
      }
    t.add(cells);
  }
  return t;
}

}  // namespace

std::string poster_markdown(const BenchResult& result) {
  std::vector<std::string> paths;  // in row order, each once
  std::vector<DeviceRun> devices;
  for (const BenchRow& r : result.rows) {
    bool seen = false;
    for (const auto& p : paths) seen |= p == r.path;
    if (!seen) {
      paths.push_back(r.path);
      devices.push_back({r.path, markdown_text(r.device)});
    }
  }
  std::ostringstream md;
  md << "# The poster's experiment\n\n"
     << "Three scenes x every configuration (interval test + refiner) that applies to each, "
        "each scene at its own step; "
     << sizes_of(result) << ", " << result.request.frames << " frames timed after "
     << result.request.warmup << " warm-up frames per row; GPU programs specialised on "
     << codegen::name_of(result.path_options.specialize)
     << ". fps = 1000 / GPU ms per frame; mean and standard deviation over the frames."
     << (has_accuracy(result)
             ? " Error figures against the certified reference (counts in pixels, |dt| in "
               "scene units over the correct hits; invalid shaded must be 0)."
             : "")
     << " Hit mismatches and |dZ| are against the baseline, " << baseline_text(result) << "."
     << "\n\n";
  if (const std::string note = hopper_note(devices); !note.empty())
    md << "> **Note.** " << note << "\n\n";
  for (size_t i = 0; i < paths.size(); ++i) {
    std::string math;
    for (const BenchRow& r : result.rows)
      if (r.path == paths[i] && !r.cuda_math.empty()) math = markdown_text(r.cuda_math);
    std::string na;
    for (const BenchRow& r : result.rows)
      if (r.path == paths[i] && !r.gpu_time_na.empty()) na = markdown_text(r.gpu_time_na);
    md << "## " << markdown_text(paths[i]) << " on " << devices[i].device
       << (math.empty() ? "" : " (CUDA " + math + ")") << "\n\n";
    if (!na.empty()) md << "GPU time and fps n/a: " << na << ".\n\n";
    md << path_table(result, paths[i]).str() << "\n";
  }
  md << floor_markdown(result);
  for (const SkippedPath& s : result.skipped) md << "- " << markdown_text(skipped_line(s)) << "\n";
  for (const std::string& line : result.refused) md << "- " << markdown_text(line) << "\n";
  return md.str();
}

}  // namespace isotrace
