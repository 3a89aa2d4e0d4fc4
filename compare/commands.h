// The `isotrace` subcommands as library functions: the CLI (main.cpp) only parses flags and
// calls these, so tests exercise the same code that users run.
#pragma once

#include <ostream>
#include <string>

#include "common/plan.h"
#include "compare/paths.h"

namespace isotrace {

struct CheckArgs {
  std::string scene;  // a scene file, or empty with `expr`
  std::string expr;   // --expr "x^2+y^2+z^2-1"
  std::string emit;   // --emit glsl|glsl-compute|cuda: print the generated source instead
  Overrides overrides;
};

struct RenderArgs {
  std::string scene;
  std::string path = "cpu";
  std::string output;  // .exr or .png
  Overrides overrides;
  PathOptions path_options;
  bool highlight_invalid = false;
  int warmup = 0;
  int frames = 1;
};

// Loads a scene file (or an --expr scene) and applies command-line overrides.
Scene load_with_overrides(const std::string& scene_path, const std::string& expr,
                          const Overrides& overrides);

// Prints the plan: surfaces, simplified expressions, derivatives, op counts, march options.
void print_plan(const Plan& plan, std::ostream& out);

int run_check(const CheckArgs& args, std::ostream& out);
int run_render(const RenderArgs& args, std::ostream& out);

}  // namespace isotrace
