// The flags that more than one subcommand takes, each declared once here (name, help text,
// validation), so that render, compare, bench, pareto, check and view spell and check them
// alike. A subcommand's own flags sit beside what reads them, in its *_command.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/plan.h"
#include "compare/harness/path_options.h"

namespace CLI {
class App;
}

namespace isotrace {

// One subcommand on the command line: its CLI11 node and what runs when it was given.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// --size --step --test --refine --tolerance: one value each, overriding [march] and [image].
struct MarchFlags {
  std::string size;
  Overrides overrides;
  // The overrides with --size read into width and height (an isotrace::Error when malformed).
  Overrides resolved() const;
};
// `with_size`: false for the viewer, whose window decides the picture's size.
void add_march_flags(CLI::App& cmd, MarchFlags& flags, bool with_size = true);

// --tests --refiners --steps: the comma-separated lists a sweep (bench, pareto) runs over.
// `default_note` says what an empty list means for this subcommand.
void add_method_list_flags(CLI::App& cmd, std::vector<std::string>& tests,
                           std::vector<std::string>& refiners, std::vector<double>& steps,
                           const std::string& default_note);

// How the paths are made (PathOptions): --specialize, --gl, --gl-workgroup, --fast-math,
// --no-cache. `gl_backend`: false for the viewer, whose GLSL runs in the window's own context.
void add_path_flags(CLI::App& cmd, PathOptions& options, bool gl_backend = true);

// Accuracy reads Z and the hit mask, which --channels display does not write: an
// isotrace::Error naming both ways out when `accuracy` is asked with that set (before anything
// renders).
void refuse_accuracy_without_depth(const PathOptions& options, bool accuracy);

// --warmup N --frames N: frames dropped, then frames timed.
// --precisions float,double and --frame local|global: what bench and pareto sweep or set
// beyond the methods (float against double; the surfaces' frames, docs/design.md).
void add_arithmetic_flags(CLI::App& cmd, std::vector<codegen::Precision>& precisions,
                          std::string& frame);

void add_frame_flags(CLI::App& cmd, int& warmup, int& frames);

// --quiet (no progress bar, no line per path that cannot run) and --json (the summary as one
// JSON object on stdout, for scripts): the commands that print a summary.
struct SummaryFlags {
  bool quiet = false;
  bool json = false;
};
void add_summary_flags(CLI::App& cmd, SummaryFlags& flags);

}  // namespace isotrace
