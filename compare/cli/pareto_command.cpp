#include <CLI/CLI.hpp>
#include <iostream>

#include "common/image/output_check.h"
#include "common/march/method_names.h"
#include "common/text/printable_text.h"
#include "compare/harness/accuracy_figures.h"

#include "compare/cli/commands.h"
#include "compare/cli/data_dir.h"
#include "compare/cli/progress_bar.h"
#include "compare/cli/warnings.h"
#include "compare/harness/bench_matrix.h"
#include "compare/harness/pareto.h"
#include "compare/report/number_text.h"
#include "compare/report/pareto_output.h"
#include "compare/report/summary_json.h"

namespace isotrace {

int run_pareto_command(const ParetoArgs& args, std::ostream& out, std::ostream* progress,
                       std::ostream& err) {
  if (args.output.empty()) throw Error("an output folder is required (-o DIR)", {}, "-o");
  if (args.scene.empty()) throw Error("give a scene file", {}, "scene");
  refuse_accuracy_without_depth(args.path_options, true);  // its x axis is an error figure
  check_folder_output(args.output, "-o");                  // before the sweep renders

  ParetoSpec spec;
  spec.scene = resolve_data_path(args.scene);
  spec.registry = path_table_registry();
  spec.paths = split_list(args.paths);
  if (spec.paths.empty()) throw Error("no path named", {}, "--paths");
  spec.tests = args.tests;
  spec.refiners = args.refiners;
  spec.steps = args.steps;
  if (!args.size.empty()) spec.size = parse_image_size(args.size, "--size");
  spec.metric = args.metric;
  spec.cost = parse_pareto_cost(args.cost);
  spec.request.warmup = args.warmup;
  spec.request.frames = args.frames;
  spec.path_options = args.path_options;
  spec.precisions = args.precisions;
  spec.frame = args.frame;
  spec.log = progress;
  // Static findings only, as for bench; pareto runs every test and refiner when none is named.
  WarningReport warnings(err, args.strict);
  warnings.add(sweep_warnings({args.scene}, args.tests.empty() ? interval_test_names() : args.tests,
                              args.steps));
  if (warnings.stop("nothing was rendered")) return WarningReport::exit_code();

  const std::unique_ptr<ProgressBar> bar = attach_progress_bar(progress, spec.progress);
  if (bar) {
    spec.reference.progress = [rows = spec.progress](size_t done, size_t total) {
      rows(done, total, "certifying the reference, rows");
    };
    spec.path_options.row_progress = [rows = spec.progress](size_t done, size_t total) {
      rows(done, total, kFrameRows);
    };
  }
  const ParetoResult result = run_pareto(spec);
  if (bar) bar->finish();

  const std::vector<std::string> files = write_pareto_files(result, args.output);
  if (args.json) {
    out << pareto_summary_json(result, files);
    return 0;
  }
  out << result.scene << " " << result.width << "x" << result.height << ", " << result.metric.label
      << " against " << cost_label(result.cost) << "; on the front:\n";
  for (const ParetoSeries& s : result.series)
    for (const ParetoPoint& p : s.points)
      if (p.optimal)
        out << "  " << s.name() << " step " << sig(p.step) << ": " << sig_cell(p.error) << ", "
            << sig_cell(p.cost) << "\n";
  out << "-> " << printable_text(files[0]) << ", " << printable_text(files[1]) << ", "
      << printable_text(files[2]) << ", " << printable_text(files[4]) << "\n";
  return 0;
}

Subcommand add_pareto_command(CLI::App& app) {
  auto args = std::make_shared<ParetoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pareto", "speed against error for one scene: a curve per test x refiner over the steps");
  cmd->add_option("scene", args->scene, "scene file (TOML)")->required();
  cmd->add_option("--paths", args->paths, "comma-separated paths")->capture_default_str();
  add_method_list_flags(*cmd, args->tests, args->refiners, args->steps,
                        "every test and refiner; steps: at least two, required");
  cmd->get_option("--steps")->required();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT (default: the scene's)");
  cmd->add_option("--metric", args->metric,
                  "error figure on x: " + std::string(accuracy_metric_list()))
      ->capture_default_str();
  cmd->add_option("--cost", args->cost, "y: time (median ms) or evals (per pixel)")
      ->check(CLI::IsMember({"time", "evals"}))
      ->capture_default_str();
  add_frame_flags(*cmd, args->warmup, args->frames);
  add_path_flags(*cmd, args->path_options);
  add_arithmetic_flags(*cmd, args->precisions, args->frame);
  cmd->add_option("-o,--output", args->output, "folder for pareto.svg, .csv, .json")->required();
  auto summary = std::make_shared<SummaryFlags>();
  add_summary_flags(*cmd, *summary);
  add_strict_flag(*cmd, args->strict);
  return {cmd, [args, summary] {
            args->json = summary->json;
            return run_pareto_command(*args, std::cout, summary->quiet ? nullptr : &std::cerr);
          }};
}

}  // namespace isotrace
