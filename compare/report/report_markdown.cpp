// report.md: the comparison for a reader. Notes first (what to know before reading the times),
// then the tables (paths, what did not run, speed ratios, image differences, accuracy when
// the accuracy hook supplies it), the pictures by relative link, and every option, so that the file
// says how to reproduce its own result.
#include <cmath>
#include <set>
#include <sstream>

#include "compare/harness/accuracy_figures.h"
#include "compare/harness/device_notes.h"
#include "compare/report/build_info.h"
#include "compare/report/compare_report.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/markdown_table.h"
#include "compare/report/number_text.h"
#include "compare/report/option_labels.h"

namespace isotrace {
namespace {

std::string ms(double v) {
  return fixed(v, 3);
}
std::string code(const std::string& s) {
  return "`" + s + "`";
}

// The scene's name and file name are the user's text: escaped (markdown_escape.h), they can
// be no picture, link or terminal escape in report.md or report.html.
void header(const Comparison& c, const std::string& date, std::ostream& md) {
  const Plan& p = c.plan;
  const auto options = p.options();
  md << "# isotrace compare: " << markdown_text(p.scene_name) << "\n\n"
     << "Scene " << markdown_code(p.scene_path.empty() ? p.scene_name : p.scene_path) << ", "
     << p.image.width << "x" << p.image.height << ", test " << code(options.at("march.test"))
     << ", refiner " << code(options.at("march.refine")) << ", step " << options.at("march.step")
     << ", tolerance " << options.at("march.tolerance") << ". " << c.request.frames
     << " frames timed after " << c.request.warmup << " warm-up frames. " << date << ", isotrace "
     << isotrace_version() << " (git " << isotrace_git_hash() << ").\n\n";
}

void notes(const Comparison& c, std::ostream& md) {
  for (const std::string& note : comparison_notes(c)) md << "> **Note.** " << note << "\n\n";
}

void paths_table(const Comparison& c, std::ostream& md) {
  MarkdownTable t({"path", "device", "driver", "frames", "GPU p50 ms", "GPU mean ms", "GPU std ms",
                   "GPU p95 ms", "GPU max ms", "wall p50 ms", "wall p95 ms", "hit pixels",
                   "invalid-root pixels"},
                  "lllrrrrrrrrrr");
  for (const PathRun& r : c.runs) {
    std::string driver = driver_of(r.result.frame.metadata);
    const std::string math = cuda_math_mode(r.result.frame.metadata);
    if (!math.empty()) driver += ", " + math;
    const std::string policy = specialization_of(r.result.frame.metadata);
    if (!policy.empty()) driver += ", specialised on " + policy;
    // A GPU clock that does not bracket the work prints no GPU figure (gpu_clock.h).
    auto gpu = [&](double v) { return r.gpu_time_na.empty() ? ms(v) : std::string("n/a"); };
    t.add({code(r.label), r.device, driver, std::to_string(r.gpu_ms.n), gpu(r.gpu_ms.p50),
           gpu(r.gpu_ms.mean), gpu(r.gpu_ms.std), gpu(r.gpu_ms.p95), gpu(r.gpu_ms.max),
           ms(r.wall_ms.p50), ms(r.wall_ms.p95), std::to_string(r.hit_pixels),
           std::to_string(r.invalid_pixels)});
  }
  md << "## Paths\n\nGPU time: timer queries (GL) or events (CUDA) around each frame; for host "
        "paths the render loop's own time. Wall time: the host's time per frame, readback "
        "included.\n\n"
     << t.str() << "\n";
  if (c.skipped.empty()) return;
  // A path's failure can quote the scene's file or its expressions: outside text.
  md << "Not run:\n\n";
  for (const SkippedPath& s : c.skipped) md << "- " << markdown_text(skipped_line(s)) << "\n";
  md << "\n";
}

std::string ratio_cell(const std::optional<stats::RatioEstimate>& r, bool not_meaningful = false) {
  if (not_meaningful) return "n/a";
  if (!r) return "-";
  return fixed(r->ratio, 3) + " [" + fixed(r->lo, 3) + ", " + fixed(r->hi, 3) + "]";
}

void ratio_table(const Comparison& c, std::ostream& md) {
  if (c.pairs.empty()) return;
  MarkdownTable t(
      {"a / b", "GPU time ratio [95% CI]", "wall time ratio [95% CI]", "CUDA math", "note"},
      "lrrll");
  for (const PairComparison& p : c.pairs) {
    std::string note = p.gpu_ratio_na.empty() ? "" : "GPU time n/a: " + p.gpu_ratio_na;
    if (!p.ratio_note.empty()) note += (note.empty() ? "" : "; ") + p.ratio_note;
    t.add({code(c.runs[p.a].label) + " / " + code(c.runs[p.b].label),
           ratio_cell(p.gpu_ratio, !p.gpu_ratio_na.empty()), ratio_cell(p.wall_ratio),
           pair_math_mode(c, p), note});
  }
  const auto& first = c.pairs.front();
  const auto& estimate = first.gpu_ratio ? first.gpu_ratio : first.wall_ratio;
  const int confidence = estimate ? int(estimate->confidence * 100 + 0.5) : 95;
  md << "## Speed ratios\n\nRatio of medians, median(a) / median(b): above 1, a is slower. "
     << "Percentile bootstrap " << confidence << "% interval.\n\n"
     << t.str() << "\n";
}

void diff_table(const Comparison& c, std::ostream& md) {
  if (c.pairs.empty()) return;
  MarkdownTable t(
      {"a vs b", "hit mismatches", "share", "median abs dZ", "p95 abs dZ", "max abs dZ", "RGB RMSE",
       "PSNR dB", "RGB max", "pixels over threshold", "normal angle p95 deg", "invalid mismatches"},
      "lrrrrrrrrrrr");
  for (const PairComparison& p : c.pairs) {
    const FrameDiff& d = p.diff;
    // A figure of a channel the set lacks is "n/a", not a 0 that reads as agreement.
    const auto depth = [&](const std::string& text) { return d.has_depth() ? text : "n/a"; };
    const auto colour = [&](const std::string& text) { return d.has_colour() ? text : "n/a"; };
    t.add({code(c.runs[p.a].label) + " vs " + code(c.runs[p.b].label),
           depth(std::to_string(d.hit_mismatches)),
           depth(fixed(100 * d.hit_mismatch_share, 3) + " %"), depth(sig_cell(d.abs_dz.p50)),
           depth(sig_cell(d.abs_dz.p95)), depth(sig_cell(d.abs_dz.max)),
           colour(sig_cell(d.rgb_rmse)), colour(psnr_text(d.psnr_db, d.colour_identical())),
           colour(sig_cell(d.rgb_max_abs)), colour(std::to_string(d.over_threshold)),
           depth(sig_cell(d.normal_angle_deg.p95)),
           d.channel_set == ChannelSet::full ? std::to_string(d.invalid_mismatches) : "n/a"});
  }
  md << "## Image differences\n\nDepth (abs dZ) and normal angles on the pixels both paths "
        "hit; colour on linear RGB clamped to [0, 1]; a pixel is over threshold when a channel "
        "differs by more than "
     << sig_cell(c.pairs.front().diff.options.colour_threshold) << ".\n\n"
     << t.str() << "\n";
}

// The accuracy figures, one row per figure and one column per path (there are far more figures
// than paths): the error figures of accuracy_figures() in its order, then their context
// (accuracy_context_figures()), each under its reader's name. The rest of what the hook returns
// (thresholds, the reference's time) is said in the prose, or is in report.json only.
void accuracy_table(const Comparison& c, std::ostream& md) {
  const PathRun* measured = nullptr;
  for (const PathRun& r : c.runs)
    if (!r.accuracy.empty() && !measured) measured = &r;
  if (!measured) return;
  std::vector<std::pair<std::string, std::string>> rows;  // (field, heading)
  for (const AccuracyFigure& f : accuracy_figures()) rows.push_back({f.field, f.label});
  for (const ContextFigure& f : accuracy_context_figures()) rows.push_back({f.field, f.label});
  std::vector<std::string> header{"figure"};
  for (const PathRun& r : c.runs) header.push_back(code(r.label));
  std::string align(c.runs.size() + 1, 'r');
  align[0] = 'l';
  MarkdownTable t(header, align);
  for (const auto& [field, heading] : rows) {
    std::vector<std::string> row{heading};
    bool any = false;
    for (const PathRun& r : c.runs) {
      auto it = r.accuracy.find(field);
      any |= it != r.accuracy.end();
      row.push_back(it == r.accuracy.end() ? "-" : sig_cell(it->second));
    }
    if (any) t.add(row);
  }
  auto figure = [&](const char* name) {
    auto it = measured->accuracy.find(name);
    return it == measured->accuracy.end() ? std::nan("") : it->second;
  };
  double reference_ms = 0;
  for (const PathRun& r : c.runs)
    if (auto it = r.accuracy.find("reference.ms"); it != r.accuracy.end())
      reference_ms += it->second;
  md << "## Accuracy against the reference\n\nEvery path's last frame against the certified "
        "reference (double precision, interval arithmetic). Counts are pixels; uncertain "
        "pixels (the reference could not certify them) are left out of every other count. A "
        "hit is correct within max("
     << sig_cell(figure("threshold.absolute")) << ", " << sig_cell(figure("threshold.relative"))
     << " t) of the certified root, t its distance from the eye; |dt| is over the correct "
        "hits, in scene units. A wrong root is a hit behind the first root, an early hit one "
        "before it; invalid shaded (roots that failed the validity check, shaded as surface) "
        "must be 0. "
     << (reference_ms > 0 ? "The reference took " + fixed(reference_ms / 1000, 1) + " s."
                          : "The reference was read from its cache.")
     << "\n\n"
     << t.str() << "\n";
}

void pictures(const Comparison& c, const ReportFiles& f, std::ostream& md) {
  md << "## Frame times\n\n![GPU time per frame](" << f.frame_times << ")\n\n"
     << "![Wall time per frame, issue to readback](" << f.wall_times << ")\n\n## Images\n\n";
  for (size_t i = 0; i < c.runs.size(); ++i)
    md << "### " << c.runs[i].label << " (" << c.runs[i].device << ")\n\n![" << c.runs[i].label
       << "](" << f.runs[i].png << ")\n\nEvery channel: [" << f.runs[i].exr << "](" << f.runs[i].exr
       << ")\n\n";
  for (size_t i = 0; i < c.pairs.size(); ++i) {
    const HeatmapFiles& h = f.pairs[i];
    const PairComparison& p = c.pairs[i];
    const std::string a = c.runs[p.a].label, b = c.runs[p.b].label;
    // The scale of each colour bar in words: the pictures' own labels are a few pixels high.
    md << "### " << a << " vs " << b << "\n\n![colour difference](" << h.colour
       << ") ![depth difference](" << h.depth << ") ![hit mask](" << h.hit_mask << ")\n\n"
       << "Left: colour difference, the largest of |R|, |G|, |B| differences (linear, clamped "
          "to [0, 1]), viridis from 0 (dark, left end of the bar) to "
       << sig_cell(p.diff.rgb_max_abs) << " (yellow, right end). Middle: depth difference "
       << "|dZ| in scene units on the pixels both hit, from 0 to " << sig_cell(p.diff.abs_dz.max)
       << "; grey where not both hit. Right: hit mask, dark where both miss, grey where both "
          "hit, orange where only "
       << a << " hits (" << p.diff.only_a << " pixels), blue where only " << b << " hits ("
       << p.diff.only_b << ").\n\n";
  }
}

// Every value is escaped: the scene's name, file name, parameter names and expressions are the
// user's text ("f = x*x" would read as emphasis), and the escapes leave numbers as they are.
void options_table(const Comparison& c, std::ostream& md) {
  MarkdownTable t({"option", "value"});
  for (const auto& [key, value] : c.plan.options())
    t.add({markdown_text(option_label(key)), markdown_text(value)});
  t.add({option_label("frames"), std::to_string(c.request.frames)});
  t.add({option_label("warmup"), std::to_string(c.request.warmup)});
  t.add({option_label("gl"), markdown_text(c.path_options.gl)});
  t.add({option_label("cuda_math"), std::string(codegen::name_of(c.path_options.cuda_math))});
  t.add({option_label("cuda_libm"), std::string(codegen::name_of(c.path_options.cuda_libm))});
  t.add({option_label("cuda_occupancy"), cuda_occupancy_text(c.path_options.cuda_occupancy)});
  t.add({option_label("precision"), std::string(codegen::name_of(c.path_options.precision))});
  t.add({option_label("specialize"), std::string(codegen::name_of(c.path_options.specialize))});
  t.add({option_label("channels"), std::string(name_of(c.path_options.channels))});
  t.add({option_label("gl_workgroup"), markdown_text(c.path_options.gl_workgroup)});
  t.add({option_label("cuda_block"), markdown_text(c.path_options.cuda_block)});
  md << "## Options\n\n" << t.str();
}

}  // namespace

std::string report_markdown(const Comparison& c, const ReportFiles& files,
                            const std::string& date) {
  std::ostringstream md;
  header(c, date, md);
  notes(c, md);
  paths_table(c, md);
  ratio_table(c, md);
  diff_table(c, md);
  accuracy_table(c, md);
  pictures(c, files, md);
  options_table(c, md);
  return md.str();
}

}  // namespace isotrace
