// report.md of `isotrace pareto` (and report.html from it): the figure, the points on the
// front, then every point, under the names a reader knows; the CSV and JSON keep the keys.
#include <sstream>

#include "compare/report/build_info.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/markdown_table.h"
#include "compare/report/number_text.h"
#include "compare/report/pareto_output.h"

namespace isotrace {
namespace {

MarkdownTable points_table(const ParetoResult& r, bool front_only) {
  MarkdownTable t({"path", "device", "test + refiner", "step", r.metric.label, cost_label(r.cost),
                   "GPU p50 ms", "wall p50 ms", "evaluations per pixel", "on the front"},
                  "lllrrrrrrl");
  for (const ParetoSeries& s : r.series)
    for (const ParetoPoint& p : s.points) {
      if (front_only && !p.optimal) continue;
      const BenchRow& row = r.bench.rows[p.row];
      const bool gpu = row.gpu_time_na.empty();
      t.add({markdown_text(s.path), markdown_text(row.device),
             markdown_text(s.test + " + " + s.refine), sig(p.step), sig_cell(p.error),
             sig_cell(p.cost), gpu ? fixed(row.gpu_ms.p50, 3) : "n/a", fixed(row.wall_ms.p50, 3),
             fixed(row.evals_per_pixel, 1), p.optimal ? "yes" : "no"});
    }
  return t;
}

}  // namespace

std::string pareto_markdown(const ParetoResult& r, const std::string& svg_file,
                            const std::string& date) {
  std::ostringstream md;
  // The scene's name, the devices and the errors are outside text (markdown_escape.h).
  md << "# isotrace pareto: " << markdown_text(r.scene) << "\n\n"
     << r.width << "x" << r.height << "; " << r.metric.label << " against " << cost_label(r.cost)
     << "; " << r.bench.request.frames << " frames timed after " << r.bench.request.warmup
     << " warm-up frames per point. " << date << ", isotrace " << isotrace_version() << " (git "
     << isotrace_git_hash() << ").\n\n"
     << "A point is on the front when no other point of the same path is at most as costly "
        "and at most as wrong, and better in one of the two. The error is measured against the "
        "certified reference.\n\n"
     << "![speed against error](" << svg_file << ")\n\n"
     << "## On the front\n\n"
     << points_table(r, true).str() << "\n## Every point\n\n"
     << points_table(r, false).str() << "\n";
  bool failed = false;
  for (const BenchRow& row : r.bench.rows) failed |= !row.ok();
  if (failed || !r.bench.skipped.empty()) md << "Not run:\n\n";
  for (const BenchRow& row : r.bench.rows)
    if (!row.ok())
      md << "- " << markdown_text(row.path) << " " << markdown_text(row.configuration()) << " step "
         << sig(row.step) << ": " << markdown_text(row.error) << "\n";
  for (const SkippedPath& s : r.bench.skipped) md << "- " << markdown_text(skipped_line(s)) << "\n";
  return md.str();
}

}  // namespace isotrace
