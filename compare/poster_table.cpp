#include "compare/poster_table.h"

#include <set>
#include <sstream>

#include "compare/device_notes.h"
#include "compare/markdown_table.h"
#include "compare/number_text.h"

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

MarkdownTable path_table(const BenchResult& result, const std::string& path) {
  MarkdownTable t({"scene", "configuration", "mean fps", "std fps", "GPU p50 ms", "GPU p95 ms",
                   "wall p50 ms", "hit mismatches vs " + result.baseline, "median abs dZ"},
                  "llrrrrrrr");
  for (const BenchRow& r : result.rows) {
    if (r.path != path) continue;
    if (!r.ok()) {
      t.add({r.scene, r.configuration(), "failed", "-", "-", "-", "-", "-", r.error});
      continue;
    }
    const bool diffed = r.diff.has_value();
    t.add({r.scene, r.configuration(), fixed(r.fps_mean, 1), fixed(r.fps_std, 1),
           fixed(r.gpu_ms.p50, 3), fixed(r.gpu_ms.p95, 3), fixed(r.wall_ms.p50, 3),
           diffed ? std::to_string(r.diff->hit_mismatches) : "-",
           diffed ? sig_cell(r.diff->abs_dz.p50) : "-"});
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
      devices.push_back({r.path, r.device});
    }
  }
  std::ostringstream md;
  md << "# The poster's experiment\n\n"
     << "Three scenes x four configurations (interval test + refiner), each scene at its own "
        "step; "
     << sizes_of(result) << ", " << result.request.frames << " frames timed after "
     << result.request.warmup
     << " warm-up frames per row. fps = 1000 / GPU ms per frame; mean and standard deviation "
        "over the frames.\n\n";
  if (const std::string note = hopper_note(devices); !note.empty())
    md << "> **Note.** " << note << "\n\n";
  for (size_t i = 0; i < paths.size(); ++i) {
    std::string math;
    for (const BenchRow& r : result.rows)
      if (r.path == paths[i] && !r.cuda_math.empty()) math = r.cuda_math;
    md << "## " << paths[i] << " on " << devices[i].device
       << (math.empty() ? "" : " (CUDA " + math + ")") << "\n\n"
       << path_table(result, paths[i]).str() << "\n";
  }
  for (const SkippedPath& s : result.skipped) md << "- " << skipped_line(s) << "\n";
  return md.str();
}

}  // namespace isotrace
