// isotrace: the command line. Thin by design: it parses flags and calls compare/commands.h.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "common/march/method_names.h"
#include "compare/commands.h"

namespace {

using namespace isotrace;

// "1920x1080" -> width, height; throws on anything else.
void parse_size(const std::string& text, Overrides& o) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0)
    throw Error("expected WIDTHxHEIGHT with positive integers, got '" + text + "'", {}, "--size");
  o.width = w;
  o.height = h;
}

// The flags every rendering subcommand shares: they override [march] and [image].
struct MarchFlags {
  std::string size;
  Overrides overrides;

  void add_to(CLI::App& app) {
    app.add_option("--size", size, "image size, WIDTHxHEIGHT (overrides [image])");
    app.add_option("--step", overrides.step, "marching step in t (overrides march.step)")
        ->check(CLI::PositiveNumber);
    app.add_option("--test", overrides.test, "interval test")
        ->check(CLI::IsMember(interval_test_names()));
    app.add_option("--refine", overrides.refine, "root refiner")
        ->check(CLI::IsMember(refiner_names()));
    app.add_option("--tolerance", overrides.tolerance, "final bracket width in t")
        ->check(CLI::PositiveNumber);
  }
  Overrides resolved() const {
    Overrides o = overrides;
    if (!size.empty()) parse_size(size, o);
    return o;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"isotrace: ray trace implicit surfaces on the GPU and compare the paths"};
  app.require_subcommand(1);

  CheckArgs check;
  MarchFlags check_flags;
  CLI::App* check_cmd = app.add_subcommand("check", "validate a scene and print its plan");
  check_cmd->add_option("scene", check.scene, "scene file (TOML)");
  check_cmd->add_option("--expr", check.expr, "check one expression without a scene file");
  check_flags.add_to(*check_cmd);

  RenderArgs render;
  MarchFlags render_flags;
  CLI::App* render_cmd = app.add_subcommand("render", "render a scene through one path");
  render_cmd->add_option("scene", render.scene, "scene file (TOML)")->required();
  render_cmd->add_option("--path", render.path, "cpu | glsl | glsl-compute | cuda");
  render_cmd->add_option("-o,--output", render.output, "output image (.exr or .png)")->required();
  render_cmd->add_flag("--highlight-invalid", render.highlight_invalid,
                       "paint pixels whose ray met an invalid root magenta");
  render_cmd->add_option("--gl", render.path_options.gl, "GL context for glsl paths")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  render_cmd->add_flag("--fast-math", render.path_options.fast_math, "cuda: --use_fast_math");
  render_cmd->add_flag("--no-cache", render.path_options.no_cache, "cuda: bypass the module cache");
  render_cmd->add_option("--warmup", render.warmup, "frames rendered and dropped")
      ->check(CLI::NonNegativeNumber);
  render_cmd->add_option("--frames", render.frames, "frames timed")->check(CLI::PositiveNumber);
  render_flags.add_to(*render_cmd);

  CLI11_PARSE(app, argc, argv);

  try {
    if (*check_cmd) {
      if (check.scene.empty() == check.expr.empty())
        throw Error("give either a scene file or --expr", {}, "check");
      check.overrides = check_flags.resolved();
      return run_check(check, std::cout);
    }
    if (*render_cmd) {
      render.overrides = render_flags.resolved();
      return run_render(render, std::cout);
    }
  } catch (const Error& e) {
    std::cerr << "isotrace: " << e.format() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "isotrace: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
