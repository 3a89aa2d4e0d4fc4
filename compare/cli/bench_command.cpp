#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "common/image/output_check.h"
#include "common/text/printable_text.h"
#include "compare/cli/commands.h"
#include "compare/cli/data_dir.h"
#include "compare/cli/number_flags.h"
#include "compare/cli/progress_bar.h"
#include "compare/cli/warnings.h"
#include "compare/harness/accuracy.h"
#include "compare/harness/bench_matrix.h"
#include "compare/harness/bench_merge.h"
#include "compare/report/bench_input.h"
#include "compare/report/bench_markdown.h"
#include "compare/report/bench_output.h"
#include "compare/report/build_info.h"
#include "compare/report/html_page.h"
#include "compare/report/poster_table.h"
#include "compare/report/summary_json.h"
#include "compare/report/text_file.h"

namespace isotrace {

namespace {

// The files of one bench result: PREFIX.csv, .json, .md and .html, and the summary on `out`.
// `bench` and `bench-merge` write the same files from a result.
void write_bench_result(const BenchResult& result, const std::string& prefix, bool json,
                        std::ostream& out) {
  const std::vector<std::string> files = write_bench_files(result, prefix);
  // The tables for a reader, as Markdown and as one self-contained page beside it.
  const std::string md =
      result.poster ? poster_markdown(result) : bench_markdown(result, utc_timestamp());
  write_text_file(prefix + ".md", md);
  const std::filesystem::path path(prefix);
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  // The tables embed no picture: the page reads no file at all.
  write_html_report(result.poster ? "The poster's experiment" : "isotrace bench", md, dir, {},
                    path.filename().string() + ".html");
  if (json) {
    out << bench_summary_json(result, {files[0], files[1], prefix + ".md", prefix + ".html"});
    return;
  }
  out << result.rows.size() << " rows -> " << printable_text(files[0]) << ", "
      << printable_text(files[1]) << ", " << printable_text(prefix) << ".md, "
      << printable_text(prefix) << ".html\n";
  // Which path the hit-mask column is against, and why: a default a reader cannot see otherwise.
  out << "baseline: " << printable_text(baseline_text(result)) << "\n";
  if (result.poster) out << "\n" << md;
}

void check_bench_outputs(const std::string& prefix) {
  for (const char* ext : {".csv", ".json", ".md", ".html"}) check_file_output(prefix + ext, "-o");
}

}  // namespace

int run_bench(const BenchArgs& args, std::ostream& out, std::ostream* progress, std::ostream& err) {
  if (args.output.empty()) throw Error("an output prefix is required (-o FILE_PREFIX)", {}, "-o");
  if (args.poster && !args.scenes.empty())
    throw Error("--poster runs the poster's own three scenes; give no scene files with it", {},
                "--poster");
  if (!args.poster && args.scenes.empty())
    throw Error("give scene files, or --poster for the poster's experiment", {}, "scenes");
  refuse_accuracy_without_depth(args.path_options, args.accuracy);
  std::optional<Shard> shard;
  if (!args.shard.empty()) shard = parse_shard(args.shard);
  // A slice writes files of its own, so that every slice of a job array can share one -o.
  const std::string prefix = shard ? args.output + "-shard" + std::to_string(shard->index) + "of" +
                                         std::to_string(shard->count)
                                   : args.output;
  // Before the matrix runs (minutes): each file it will write can be written.
  check_bench_outputs(prefix);

  BenchSpec spec;
  if (args.poster) {
    spec = poster_spec(resolve_data_path(args.poster_scenes));
    // Every test that applies, both refiners, unless narrowed on the command line.
    if (!args.tests.empty()) spec.tests = args.tests;
    if (!args.refiners.empty()) spec.refiners = args.refiners;
  } else {
    for (const std::string& scene : args.scenes) spec.scenes.push_back(resolve_data_path(scene));
    spec.tests = args.tests;
    spec.refiners = args.refiners;
  }
  spec.steps = args.steps;
  spec.shard = shard;
  // Static findings only: a bench keeps no frame per row to look at afterwards.
  WarningReport warnings(err, args.strict);
  warnings.add(sweep_warnings(spec.scenes, spec.tests, spec.steps));
  if (warnings.stop("nothing was rendered")) return WarningReport::exit_code();
  for (const std::string& s : args.sizes) spec.sizes.push_back(parse_image_size(s));
  spec.samples = args.samples;
  spec.registry = path_table_registry();
  spec.paths = split_list(args.paths);
  if (spec.paths.empty()) throw Error("no path named", {}, "--paths");
  spec.request.warmup = args.warmup;
  spec.request.frames = args.frames;
  spec.path_options = args.path_options;
  spec.precisions = args.precisions;
  spec.frame = args.frame;
  spec.baseline = args.baseline;
  spec.log = progress;

  const std::unique_ptr<ProgressBar> bar = attach_progress_bar(progress, spec.progress);
  reference::ReferenceOptions reference;
  if (bar) {
    reference.progress = [rows = spec.progress](size_t done, size_t total) {
      rows(done, total, "certifying the reference, rows");
    };
    spec.path_options.row_progress = [rows = spec.progress](size_t done, size_t total) {
      rows(done, total, kFrameRows);
    };
  }
  if (args.accuracy) spec.accuracy = reference_accuracy_hook(reference);
  BenchResult result = run_bench_matrix(spec);
  result.poster = args.poster;
  if (bar) bar->finish();
  write_bench_result(result, prefix, args.json, out);
  return 0;
}

int run_bench_merge(const BenchMergeArgs& args, std::ostream& out) {
  if (args.output.empty()) throw Error("an output prefix is required (-o FILE_PREFIX)", {}, "-o");
  if (args.slices.empty()) throw Error("give the slices' .json files", {}, "slices");
  check_bench_outputs(args.output);
  std::vector<BenchSlice> slices;
  for (const std::string& file : args.slices) slices.push_back({file, read_bench_json(file)});
  write_bench_result(merge_bench_slices(slices), args.output, args.json, out);
  return 0;
}

Subcommand add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "time a matrix of scenes x paths x tests x refiners x steps x sizes x samples (CSV, JSON)");
  cmd->add_option("scenes", args->scenes, "scene files (TOML)");
  cmd->add_flag("--poster", args->poster,
                "the poster's experiment: its three scenes x every interval test that applies x "
                "bisection|ridders, and taylor x the other refiners");
  cmd->add_option("--poster-scenes", args->poster_scenes, "folder of the poster's scenes")
      ->capture_default_str();
  cmd->add_option("--paths", args->paths, "comma-separated paths, or all")->capture_default_str();
  add_method_list_flags(*cmd, args->tests, args->refiners, args->steps, "each scene's");
  cmd->add_option("--sizes", args->sizes, "WIDTHxHEIGHT sizes (default: each scene's)")
      ->delimiter(',');
  // Checked with the scene's own image.samples rule when each cell is made (apply_overrides).
  cmd->add_option("--samples", args->samples,
                  "rays per pixel, e.g. 1,4: n x n in a fixed rotated grid, 1 to 64 (default: "
                  "each scene's image.samples)")
      ->delimiter(',')
      ->check(whole_number_from(1));
  cmd->add_option("--baseline", args->baseline,
                  "path every row is diffed against (default: the first of --paths)");
  add_frame_flags(*cmd, args->warmup, args->frames);
  add_path_flags(*cmd, args->path_options);
  add_arithmetic_flags(*cmd, args->precisions, args->frame);
  cmd->add_flag("--accuracy,!--no-accuracy", args->accuracy,
                "error columns against the certified reference, one reference render per scene "
                "and size (default: on)");
  cmd->add_option("-o,--output", args->output,
                  "FILE_PREFIX: writes FILE_PREFIX.csv, .json (and .md with --poster)")
      ->required();
  auto summary = std::make_shared<SummaryFlags>();
  add_summary_flags(*cmd, *summary);
  add_strict_flag(*cmd, args->strict);
  cmd->add_option("--shard", args->shard,
                  "i/n: run the i-th of n slices of the matrix only (cell c is slice c mod n + 1), "
                  "written to FILE_PREFIX-shard<i>of<n>.*; join them with bench-merge");
  return {cmd, [args, summary] {
            args->json = summary->json;
            return run_bench(*args, std::cout, summary->quiet ? nullptr : &std::cerr);
          }};
}

Subcommand add_bench_merge_command(CLI::App& app) {
  auto args = std::make_shared<BenchMergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench-merge",
      "join the slices of a sharded bench (bench --shard i/n) into one CSV, JSON and report");
  cmd->add_option("slices", args->slices, "every slice's FILE_PREFIX-shard<i>of<n>.json")
      ->required();
  cmd->add_option("-o,--output", args->output, "FILE_PREFIX: writes .csv, .json, .md, .html")
      ->required();
  cmd->add_flag("--json", args->json, "print the summary as one JSON object");
  return {cmd, [args] { return run_bench_merge(*args, std::cout); }};
}

}  // namespace isotrace
