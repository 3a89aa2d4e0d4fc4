#include <CLI/CLI.hpp>
#include <iostream>

#include "common/diagnose/findings.h"
#include "common/image/frame_channels.h"
#include "common/image/image_file.h"
#include "common/image/output_check.h"
#include "common/text/printable_text.h"
#include "compare/cli/commands.h"
#include "compare/cli/progress_bar.h"
#include "compare/cli/warnings.h"

namespace isotrace {

int run_render(const RenderArgs& args, std::ostream& out, std::ostream& err) {
  if (args.output.empty())
    throw Error("an output file is required (-o out.exr or out.png)", {}, "-o");
  // The output is checked before anything renders: a wrong extension or folder costs no render.
  check_image_output(args.output, "-o");
  Scene scene = load_with_overrides(args.scene, "", args.overrides);
  scene.shading.highlight_invalid = args.highlight_invalid;
  const Plan plan = make_plan(scene);
  WarningReport warnings(err, args.strict);
  warnings.add(plan_warnings(plan));
  if (warnings.stop("nothing was rendered")) return WarningReport::exit_code();
  // A frame of the cpu path at 1920x1080 takes seconds: its rows on the bar, on a terminal.
  ProgressCallback progress;
  const std::unique_ptr<ProgressBar> bar = attach_progress_bar(args.progress, progress);
  PathOptions options = args.path_options;
  if (bar)
    options.row_progress = [progress](size_t done, size_t total) {
      progress(done, total, kFrameRows);
    };
  std::unique_ptr<Path> path = make_path(args.path, options);
  RenderRequest request;
  request.warmup = args.warmup;
  request.frames = args.frames;
  RenderResult result = path->render(plan, request);
  if (bar) bar->finish();
  result.frame.metadata["path"] = path->name();
  result.frame.metadata["device"] = path->device();
  warnings.add(frame_warnings(plan, result.frame, path->name()));
  if (warnings.stop("the image was not written")) return WarningReport::exit_code();
  write_image(result.frame, args.output);

  const Frame& f = result.frame;
  size_t hits = 0, invalid = 0;
  for (size_t k = 0; k < f.pixel_count(); ++k) {
    hits += f.has_depth() && f.hit(k);
    invalid += !f.invalid.empty() && f.invalid[k] != 0;
  }
  out << path->name() << " on " << path->device() << ": " << plan.image.width << "x"
      << plan.image.height << ", --channels " << name_of(channel_set_of(f));
  if (f.has_depth()) out << ", " << hits << " hit pixels";
  if (!f.invalid.empty()) out << ", " << invalid << " pixels with invalid roots";
  if (!result.times.wall_ms.empty()) out << ", last frame " << result.times.wall_ms.back() << " ms";
  out << " -> " << printable_text(args.output) << "\n";
  return 0;
}

Subcommand add_render_command(CLI::App& app) {
  struct State {
    RenderArgs args;
    MarchFlags march;
  };
  auto s = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("render", "render a scene through one path");
  cmd->add_option("scene", s->args.scene, "scene file (TOML)")->required();
  cmd->add_option("--path", s->args.path, "one of: " + path_name_list())
      ->check(CLI::IsMember(path_names()))
      ->capture_default_str();
  cmd->add_option("-o,--output", s->args.output, "output image (.exr or .png)")->required();
  cmd->add_flag("--highlight-invalid", s->args.highlight_invalid,
                "paint pixels whose ray met an invalid root magenta");
  add_frame_flags(*cmd, s->args.warmup, s->args.frames);
  add_path_flags(*cmd, s->args.path_options);
  add_march_flags(*cmd, s->march);
  add_strict_flag(*cmd, s->args.strict);
  auto quiet = std::make_shared<bool>(false);
  cmd->add_flag("-q,--quiet", *quiet,
                "no progress bar (there is none either when stderr is not a terminal)");
  return {cmd, [s, quiet] {
            s->args.overrides = s->march.resolved();
            s->args.progress = *quiet ? nullptr : &std::cerr;
            return run_render(s->args, std::cout);
          }};
}

}  // namespace isotrace
