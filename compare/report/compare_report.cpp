#include "compare/report/compare_report.h"

#include <filesystem>

#include "common/image/image_file.h"
#include "compare/harness/device_notes.h"
#include "compare/report/build_info.h"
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

std::vector<std::string> comparison_notes(const Comparison& c) {
  std::vector<std::string> notes;
  std::vector<DeviceRun> devices;
  bool host_path = false;
  for (const PathRun& r : c.runs) {
    devices.push_back({r.path, r.device});
    host_path |= driver_of(r.result.frame.metadata) == "none (host code)";
  }
  if (std::string hopper = hopper_note(devices); !hopper.empty()) notes.push_back(hopper);
  for (const PathRun& r : c.runs) {
    // Seen on llvmpipe: the fragment path's timer queries give 0.05 ms for a 1280x720 frame
    // whose wall time is 65 ms (0.3 of 4.8 ms at 320x180), while the compute path's bracket
    // 90 % of its wall time. A GPU time that small beside the wall time is not the frame's cost.
    if (r.device.find("llvmpipe") == std::string::npos || !(r.gpu_ms.p50 < 0.25 * r.wall_ms.p50))
      continue;
    notes.push_back(r.label + " on llvmpipe: its median GPU time (" + fixed(r.gpu_ms.p50, 3) +
                    " ms) is a small fraction of its wall time (" + fixed(r.wall_ms.p50, 3) +
                    " ms). Mesa's CPU rasteriser defers the fragment work to the flush, outside "
                    "the timer queries, so the wall time is this path's cost here.");
  }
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
  if (mode.empty()) mode = c.path_options.fast_math ? "fast-math on" : "fast-math off";
  return "cuda " + mode;
}

std::string frame_time_svg(const Comparison& c, FrameClock clock) {
  std::vector<NamedSamples> series;
  for (const PathRun& r : c.runs)
    series.push_back({r.label + " (" + r.device + ")",
                      clock == FrameClock::gpu ? r.result.times.gpu_ms : r.result.times.wall_ms});
  const std::string what = clock == FrameClock::gpu
                               ? ": GPU time per frame, "
                               : ": wall time per frame (issue to readback), ";
  return svg_histograms(c.plan.scene_name + what + std::to_string(c.plan.image.width) + "x" +
                            std::to_string(c.plan.image.height),
                        series, "ms");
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
  write_text_file((root / files.markdown).string(), report_markdown(c, files, date));
  write_text_file((root / files.json).string(), report_json(c, files, date));
  staged.commit(earlier);
  return files;
}

}  // namespace isotrace
