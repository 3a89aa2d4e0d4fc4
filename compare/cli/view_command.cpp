// The `view` subcommand's flags: the march and path flags every subcommand shares
// (compare/cli/flags.h), and the window's own.
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/image/output_check.h"
#include "common/size_text.h"
#include "compare/cli/commands.h"
#include "compare/cli/number_flags.h"
#include "compare/viewer/viewer.h"

namespace isotrace {

Subcommand add_view_command(CLI::App& app) {
  struct State {
    ViewArgs args;
    MarchFlags march;
  };
  auto s = std::make_shared<State>();
  ViewArgs& args = s->args;
  CLI::App* cmd = app.add_subcommand(
      "view", "open a window: glsl | cuda side by side, live, with their difference");
  cmd->add_option("scene", args.scene, "scene file (TOML)")->required();
  cmd->add_option_function<std::string>(
         "--window",
         [&args](const std::string& text) {
           const auto size = parse_width_x_height(text);
           if (!size || size->first < 64 || size->second < 64)
             throw CLI::ValidationError("--window", "expected WIDTHxHEIGHT, each >= 64: " + text);
           args.width = size->first;
           args.height = size->second;
         },
         "window size, WIDTHxHEIGHT, panel included (default 1440x720)")
      ->type_name("WxH");
  cmd->add_option("--right", args.right, "path on the right (auto: cuda, else glsl-compute)")
      ->check(CLI::IsMember(viewer_right_names()))
      ->capture_default_str();
  cmd->add_option("--mode", args.mode, "what the view shows")
      ->check(CLI::IsMember({"side-by-side", "left", "right", "difference", "hit-mask"}))
      ->capture_default_str();
  cmd->add_option("--difference", args.difference, "what the difference mode shows")
      ->check(CLI::IsMember({"colour", "depth"}))
      ->capture_default_str();
  cmd->add_option("--scale", args.scale, "render scale of the pictures")
      ->check(number_between(0.125, 1.0))
      ->capture_default_str();
  cmd->add_flag("--highlight-invalid", args.highlight_invalid,
                "paint pixels whose ray met an invalid root magenta");
  add_march_flags(*cmd, s->march, /*with_size=*/false);
  add_path_flags(*cmd, args.path_options, /*gl_backend=*/false);
  cmd->add_option("--screenshot", args.screenshot,
                  "render --frames frames, save the window as this PNG, exit");
  cmd->add_option("--frames", args.frames, "frames a screenshot run renders")
      ->check(whole_number_from(1))
      ->capture_default_str();
  cmd->add_option("--type-expression", args.type_expression,
                  "after the first frame, enter this into the first expression field (as if "
                  "typed, then Enter)");
  cmd->add_flag("--offscreen", args.offscreen,
                "no window: draw into an EGL pbuffer of the --window size on the headless GPU "
                "(needs --screenshot)");
  cmd->add_option("--gl-api", args.gl_api, "the window's GL context: native (GLX on X11) or egl")
      ->check(CLI::IsMember({"native", "egl"}))
      ->capture_default_str();
  cmd->callback([&args, cmd] {
    if (args.offscreen && args.screenshot.empty())
      throw CLI::ValidationError("--offscreen",
                                 "an offscreen viewer shows nothing: give --screenshot FILE.png");
    if (args.offscreen && cmd->count("--gl-api") > 0)
      throw CLI::ValidationError("--gl-api", "applies to a window; --offscreen uses EGL's device");
    if (args.path_options.precision != codegen::Precision::f32)
      throw CLI::ValidationError(
          "--precision",
          "the viewer marches in float only (render, compare, bench and pareto take "
          "--precision double)");
  });
  return {cmd, [s] {
            s->args.overrides = s->march.resolved();
            // Before a window opens or a frame renders: the viewer writes PNG only.
            if (!s->args.screenshot.empty())
              check_image_output(s->args.screenshot, "--screenshot", /*png_only=*/true);
            return run_view(load_with_overrides(s->args.scene, "", s->args.overrides), s->args,
                            std::cout);
          }};
}

}  // namespace isotrace
