#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "common/diagnose/findings.h"
#include "common/image/output_check.h"
#include "common/text/printable_text.h"
#include "compare/cli/commands.h"
#include "compare/cli/progress_bar.h"
#include "compare/cli/warnings.h"
#include "compare/harness/accuracy.h"
#include "compare/report/compare_report.h"
#include "compare/report/summary_json.h"

namespace isotrace {

int run_compare(const CompareArgs& args, std::ostream& out, std::ostream& err) {
  if (args.output.empty()) throw Error("a report folder is required (-o DIR)", {}, "-o");
  if (args.frames < 1) throw Error("--frames must be at least 1", {}, "--frames");
  if (args.warmup < 0) throw Error("--warmup must not be negative", {}, "--warmup");
  // The scene and its expressions are checked before anything renders or is written, so a
  // bad scene leaves no folder and no half report behind.
  refuse_accuracy_without_depth(args.path_options, args.accuracy);
  const Plan plan = make_plan(load_with_overrides(args.scene, "", args.overrides));
  // And the report folder, before the paths render: it can be made, or replaced.
  check_folder_output(args.output, "-o");
  WarningReport warnings(err, args.strict);
  warnings.add(plan_warnings(plan));
  if (warnings.stop("nothing was rendered")) return WarningReport::exit_code();

  CompareSpec spec;
  spec.registry = path_table_registry();
  spec.paths = split_list(args.paths);
  if (spec.paths.empty()) throw Error("no path named", {}, "--paths");
  spec.request.warmup = args.warmup;
  spec.request.frames = args.frames;
  spec.path_options = args.path_options;
  ProgressCallback progress;
  const std::unique_ptr<ProgressBar> bar = attach_progress_bar(args.progress, progress);
  spec.progress = progress;
  reference::ReferenceOptions reference;
  if (bar) {
    reference.progress = [progress](size_t rows_done, size_t rows) {
      progress(rows_done, rows, "certifying the reference, rows");
    };
    spec.path_options.row_progress = [progress](size_t rows_done, size_t rows) {
      progress(rows_done, rows, kFrameRows);
    };
  }
  if (args.accuracy) spec.accuracy = reference_accuracy_hook(reference);
  const Comparison c = run_comparison(plan, spec);
  if (bar) bar->finish();
  // One probe for all the paths whose image came back empty: they ran the same plan.
  std::string empty_paths;
  const Frame* empty_frame = nullptr;
  for (const PathRun& run : c.runs)
    if (run.hit_pixels == 0 && run.result.frame.has_depth()) {
      empty_paths += (empty_paths.empty() ? "" : ", ") + run.label;
      empty_frame = &run.result.frame;
    }
  if (empty_frame) warnings.add(frame_warnings(plan, *empty_frame, empty_paths));
  if (warnings.stop("no report was written")) return WarningReport::exit_code();
  const ReportFiles files = write_compare_report(c, args.output);
  if (args.json) {
    out << compare_summary_json(c, args.output, files);
    return 0;
  }
  print_compare_summary(c, out);
  const std::filesystem::path dir(args.output);
  out << "report: " << printable_text((dir / files.html).string()) << " ("
      << printable_text((dir / files.markdown).string()) << ", "
      << printable_text((dir / files.json).string()) << ")\n";
  return 0;
}

Subcommand add_compare_command(CLI::App& app) {
  struct State {
    CompareArgs args;
    MarchFlags march;
    SummaryFlags summary;
  };
  auto s = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "render one scene through several paths; write report.json, report.md, images");
  cmd->add_option("scene", s->args.scene, "scene file (TOML)")->required();
  cmd->add_option("--paths", s->args.paths,
                  "comma-separated paths (" + path_name_list() +
                      "), or all (every path that can run here but the reference)")
      ->capture_default_str();
  cmd->add_option("-o,--output", s->args.output, "report folder")->capture_default_str();
  add_frame_flags(*cmd, s->args.warmup, s->args.frames);
  add_path_flags(*cmd, s->args.path_options);
  cmd->add_flag("--accuracy,!--no-accuracy", s->args.accuracy,
                "measure every path against the certified reference (default: on)");
  add_march_flags(*cmd, s->march);
  add_summary_flags(*cmd, s->summary);
  add_strict_flag(*cmd, s->args.strict);
  return {cmd, [s] {
            s->args.overrides = s->march.resolved();
            s->args.json = s->summary.json;
            s->args.progress = s->summary.quiet ? nullptr : &std::cerr;
            return run_compare(s->args, std::cout);
          }};
}

}  // namespace isotrace
