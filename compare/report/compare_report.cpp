#include "compare/report/compare_report.h"

#include <filesystem>

#include "common/image/image_file.h"
#include "compare/harness/device_notes.h"
#include "compare/report/build_info.h"
#include "compare/report/html_page.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/number_text.h"
#include "compare/report/staged_folder.h"
#include "compare/report/stale_report_files.h"
#include "compare/report/svg_plot.h"
#include "compare/report/text_file.h"

namespace isotrace {
namespace {

std::string heatmap_name(const std::string& full) {
  return std::filesystem::path(full).filename().string();
}

}  // namespace

ReportFiles report_file_names(const Comparison& c) {
  ReportFiles f;
  for (const PathRun& r : c.runs) f.runs.push_back({r.label + ".exr", r.label + ".png"});
  for (const PairComparison& p : c.pairs) {
    const std::string prefix = c.runs[p.a].label + "-vs-" + c.runs[p.b].label;
    f.pairs.push_back({prefix + "-colour.png", prefix + "-depth.png", prefix + "-hitmask.png"});
  }
  return f;
}

std::vector<std::string> ReportFiles::pictures() const {
  std::vector<std::string> names;
  for (const Images& r : runs) names.push_back(r.png);
  for (const HeatmapFiles& h : pairs) names.insert(names.end(), {h.colour, h.depth, h.hit_mask});
  names.push_back(frame_times);
  names.push_back(wall_times);
  return names;
}

std::vector<std::string> comparison_notes(const Comparison& c) {
  std::vector<std::string> notes;
  std::vector<DeviceRun> devices;
  bool host_path = false;
  for (const PathRun& r : c.runs) {
    devices.push_back({r.path, r.device});
    host_path |= driver_of(r.result.frame.metadata) == "none (host code)";
  }
  if (std::string hopper = hopper_note(devices); !hopper.empty()) notes.push_back(hopper);
  for (const PathRun& r : c.runs)
    if (!r.gpu_time_na.empty())
      notes.push_back(r.label + " on " + r.device + ": GPU time n/a. " + r.gpu_time_na +
                      ". Its GPU-time ratios are n/a as well; the wall-time ratios are the ones "
                      "to read.");
  if (host_path)
    notes.push_back(
        "For paths that run on the host (cpu, reference) the GPU time is the "
        "render loop's own time: there is no device and no readback.");
  return notes;
}

std::string pair_math_mode(const Comparison& c, const PairComparison& pair) {
  const PathRun& a = c.runs[pair.a];
  const PathRun& b = c.runs[pair.b];
  if (!is_glsl_vs_cuda(a.path, b.path)) return "";
  const PathRun& cuda = is_cuda(a.path) ? a : b;
  std::string mode = cuda_math_mode(cuda.result.frame.metadata);
  if (mode.empty()) mode = "math " + std::string(codegen::name_of(c.path_options.cuda_math));
  return "cuda " + mode;
}

std::string frame_time_svg(const Comparison& c, FrameClock clock) {
  const bool gpu = clock == FrameClock::gpu;
  std::vector<TimeSeries> series;
  for (const PathRun& r : c.runs)
    series.push_back({r.label, r.device, gpu ? r.result.times.gpu_ms : r.result.times.wall_ms,
                      gpu ? r.gpu_time_na : ""});
  const std::string size =
      std::to_string(c.plan.image.width) + "x" + std::to_string(c.plan.image.height);
  // The scene's name is the user's: no control or bidi character reaches the figure.
  return svg_time_cdf(
      visible_text(c.plan.scene_name) + " " + size +
          (gpu ? ": GPU time per frame" : ": wall time per frame, issue to readback"),
      series, gpu ? "GPU time per frame (ms)" : "wall time per frame (ms)", "ms");
}

ReportFiles write_compare_report(const Comparison& c, const std::string& dir) {
  // Every file goes into a staging folder that replaces `dir` only once all are written
  // (staged_folder.h): a run that stops part way leaves the earlier report whole.
  StagedFolder staged(dir);
  const std::filesystem::path root(staged.path());
  const ReportFiles files = report_file_names(c);
  // Read before this report replaces it: what an earlier report in this folder wrote.
  const std::vector<std::string> earlier = files_listed_by_report(dir);

  for (size_t i = 0; i < c.runs.size(); ++i) {
    write_image(c.runs[i].result.frame, (root / files.runs[i].exr).string());
    write_image(c.runs[i].result.frame, (root / files.runs[i].png).string());
  }
  for (size_t i = 0; i < c.pairs.size(); ++i) {
    const PairComparison& p = c.pairs[i];
    const std::string prefix = (root / (c.runs[p.a].label + "-vs-" + c.runs[p.b].label)).string();
    const HeatmapFiles written =
        write_heatmaps(c.runs[p.a].result.frame, c.runs[p.b].result.frame, prefix);
    if (heatmap_name(written.colour) != files.pairs[i].colour)
      throw Error("heatmap written as " + written.colour + ", expected " + files.pairs[i].colour);
  }
  write_text_file((root / files.frame_times).string(), frame_time_svg(c, FrameClock::gpu));
  write_text_file((root / files.wall_times).string(), frame_time_svg(c, FrameClock::wall));
  const std::string date = utc_timestamp();
  const std::string markdown = report_markdown(c, files, date);
  write_text_file((root / files.markdown).string(), markdown);
  write_html_report("isotrace compare: " + visible_text(c.plan.scene_name), markdown, root.string(),
                    files.pictures(), files.html);
  write_text_file((root / files.json).string(), report_json(c, files, date));
  staged.commit(earlier);
  return files;
}

}  // namespace isotrace
