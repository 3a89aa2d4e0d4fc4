// The files of one `isotrace compare` run, all in one folder: report.json (every figure),
// report.md (tables, pictures linked by relative name), each path's EXR and PNG, the heatmaps of
// each pair, and frame-times.svg (a GPU-time histogram per path).
#pragma once

#include <string>
#include <vector>

#include "compare/harness/comparison.h"
#include "compare/report/heatmap.h"

namespace isotrace {

// File names relative to the report's folder.
struct ReportFiles {
  struct Images {
    std::string exr, png;
  };
  std::vector<Images> runs;         // per Comparison::runs
  std::vector<HeatmapFiles> pairs;  // per Comparison::pairs: "<a>-vs-<b>-colour.png", ...
  std::string frame_times = "frame-times.svg";
  std::string wall_times = "wall-times.svg";  // issue to readback, per frame
  std::string json = "report.json";
  std::string markdown = "report.md";
  std::string html = "report.html";  // report.md as one self-contained page (html_page.h)

  // The pictures and figures by name: the only files report.html embeds (page_sources.h).
  std::vector<std::string> pictures() const;
};

ReportFiles report_file_names(const Comparison& c);

// What a reader must know before reading the figures: the Hopper note (device_notes.h) when a
// run is on such a part, and what "gpu time" means for host paths.
std::vector<std::string> comparison_notes(const Comparison& c);

// "cuda fast-math off" for a GLSL-vs-CUDA pair, else empty: printed beside every such ratio.
std::string pair_math_mode(const Comparison& c, const PairComparison& pair);

// The documents, as text. `date` is printed as given (build_info.h's utc_timestamp()).
std::string report_json(const Comparison& c, const ReportFiles& files, const std::string& date);
std::string report_markdown(const Comparison& c, const ReportFiles& files, const std::string& date);

// The frame-time figures: one histogram per run, named by label and device, of its GPU time
// (frame-times.svg) or of its wall time from issue to the end of readback (wall-times.svg).
enum class FrameClock { gpu, wall };
std::string frame_time_svg(const Comparison& c, FrameClock clock);

// Writes every file into a staging folder beside `dir` and then puts it in `dir`'s place
// (staged_folder.h), creating the parents when missing: `dir` holds either the earlier report
// or this one, whole, never a mix. Files in `dir` that the earlier report did not write are
// kept. Throws isotrace::Error; the earlier report is then untouched.
ReportFiles write_compare_report(const Comparison& c, const std::string& dir);

// The short summary `isotrace compare` prints: per path the median GPU time, its std and the
// median wall time; per pair hit mismatches, median |dZ|, PSNR and the GPU-time ratio.
void print_compare_summary(const Comparison& c, std::ostream& out);

}  // namespace isotrace
