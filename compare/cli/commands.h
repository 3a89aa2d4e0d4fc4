// The `isotrace` subcommands as library functions: the CLI (main.cpp) only parses flags and
// calls these, so tests exercise the same code that users run.
#pragma once

#include <iostream>
#include <ostream>
#include <string>
#include <vector>

#include "common/plan.h"
#include "compare/cli/flags.h"
#include "compare/harness/path_options.h"
#include "compare/paths/path_table.h"

namespace isotrace {

struct CheckArgs {
  std::string scene;           // a scene file, or empty with `expr`
  std::string expr;            // --expr "x^2+y^2+z^2-1"
  std::string emit;            // --emit glsl|glsl-compute|cuda: print the generated source instead
  std::string cubin;           // --cubin FILE: write the cuda kernel's CUBIN there instead
  std::string arch = "sm_90";  // --arch: what --cubin compiles for (no device is asked)
  Overrides overrides;
  PathOptions path_options;  // --specialize and --gl-workgroup decide the emitted source
  bool strict = false;       // --strict: warnings are errors (compare/cli/warnings.h)
};

struct RenderArgs {
  std::string scene;
  std::string path = path_name(PathId::cpu);
  std::string output;  // .exr or .png
  Overrides overrides;
  PathOptions path_options;
  bool highlight_invalid = false;
  int warmup = 0;
  int frames = 1;
  bool strict = false;
  std::ostream* progress = nullptr;  // the progress bar's stream (stderr from the CLI), or none
};

struct CompareArgs {
  std::string scene;
  std::string paths = "all";           // comma-separated; "all": every known path that can run here
  std::string output = "out/compare";  // the report's folder
  Overrides overrides;
  PathOptions path_options;
  int warmup = 3;
  int frames = 20;
  // Accuracy of every path against the certified reference (compare/accuracy.h): one reference
  // render of the scene, about 1 s per 320x180 on 2 cores, growing with the pixels.
  bool accuracy = true;
  bool json = false;                 // --json: the summary as JSON
  std::ostream* progress = nullptr;  // the progress bar's stream (stderr from the CLI), or none
  bool strict = false;
};

struct BenchArgs {
  std::vector<std::string> scenes;
  std::string paths = "all";
  std::vector<std::string> tests, refiners;  // empty: each scene's own
  std::vector<double> steps;                 // empty: each scene's own
  std::vector<std::string> sizes;            // WIDTHxHEIGHT; empty: each scene's own
  std::vector<int> samples;                  // --samples: rays per pixel, a matrix dimension
  std::string baseline;                      // empty: the first of --paths
  std::string output;                        // FILE_PREFIX: .csv, .json (and .md for --poster)
  bool poster = false;                       // the poster's experiment (bench_matrix.h)
  std::string poster_scenes = "scenes/poster";
  PathOptions path_options;
  std::vector<codegen::Precision> precisions;  // --precisions; empty: --precision alone
  std::string frame;                           // --frame; empty: each scene's
  int warmup = 2;
  int frames = 10;
  // The reference's error columns (compare/accuracy.h), one reference render per (scene, size)
  // shared by all the rows of that geometry.
  bool accuracy = true;
  bool json = false;  // --json: the summary as JSON
  bool strict = false;
  std::string shard;  // --shard i/n: this slice only, written to FILE_PREFIX-shard<i>of<n>.*
};

struct BenchMergeArgs {
  std::vector<std::string> slices;  // the slices' .json files
  std::string output;               // FILE_PREFIX, as bench's
  bool json = false;
};

struct ParetoArgs {
  std::string scene;
  std::string paths = path_name(PathId::cpu);
  std::vector<std::string> tests, refiners;  // empty: every test, every refiner
  std::vector<double> steps;                 // at least two
  std::string size;                          // WIDTHxHEIGHT; empty: the scene's own
  std::string metric = "wrong_pixels";       // compare/accuracy_figures.h
  std::string cost = "time";                 // time | evals
  std::string output;                        // DIR: pareto.svg, pareto.csv, pareto.json
  PathOptions path_options;
  std::vector<codegen::Precision> precisions;  // --precisions; empty: --precision alone
  std::string frame;                           // --frame; empty: the scene's
  int warmup = 1;
  int frames = 5;
  bool json = false;  // --json: the summary as JSON
  bool strict = false;
};

// Loads a scene file (or an --expr scene) and applies command-line overrides.
Scene load_with_overrides(const std::string& scene_path, const std::string& expr,
                          const Overrides& overrides);

// Prints the plan: surfaces, simplified expressions, derivatives, op counts, march options.
void print_plan(const Plan& plan, std::ostream& out);

// Each command prints its warnings (common/diagnose/findings.h) to `err`, one line each, and
// returns kStrictExitCode (compare/cli/warnings.h) instead of going on when args.strict is set
// and there is one.
int run_check(const CheckArgs& args, std::ostream& out, std::ostream& err = std::cerr);
int run_render(const RenderArgs& args, std::ostream& out, std::ostream& err = std::cerr);
// Writes the report under args.output and prints its summary. Paths that cannot run are
// reported in one line each and skipped; a bad scene throws before anything is written.
int run_compare(const CompareArgs& args, std::ostream& out, std::ostream& err = std::cerr);
// Writes <output>.csv and <output>.json (and <output>.md for --poster, also printed last);
// `progress` (stderr from the CLI; may be null) gets the progress bar.
int run_bench(const BenchArgs& args, std::ostream& out, std::ostream* progress,
              std::ostream& err = std::cerr);
// bench-merge: reads every slice, merges them (bench_merge.h), writes the files as bench does.
int run_bench_merge(const BenchMergeArgs& args, std::ostream& out);
// Writes DIR/pareto.svg, .csv and .json (compare/pareto.h) and prints the front.
int run_pareto_command(const ParetoArgs& args, std::ostream& out, std::ostream* progress,
                       std::ostream& err = std::cerr);

// Each subcommand's flags, registered on `app` (compare/cli/flags.h for the shared ones); the
// returned run() calls the function above with what was parsed.
Subcommand add_check_command(CLI::App& app);
Subcommand add_render_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_bench_command(CLI::App& app);
Subcommand add_bench_merge_command(CLI::App& app);
Subcommand add_pareto_command(CLI::App& app);
Subcommand add_view_command(CLI::App& app);

}  // namespace isotrace
