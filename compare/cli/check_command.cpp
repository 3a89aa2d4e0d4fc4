#include <CLI/CLI.hpp>
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "common/diagnose/findings.h"
#include "common/image/atomic_file.h"
#include "common/image/output_check.h"
#include "common/march/method_names.h"
#include "common/scene/scene_loader.h"
#include "common/text/number_text.h"
#include "compare/cli/commands.h"
#include "compare/cli/data_dir.h"
#include "compare/cli/warnings.h"
#include "shader_path/glsl_emitter.h"
#ifdef ISOTRACE_HAVE_CUDA
#include <fstream>

#include "compare/paths/cuda_options.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"
#endif

namespace isotrace {
namespace {

void print_counts(const char* label, const expr::Program& p, std::ostream& out) {
  const expr::OpCounts c = p.op_counts();
  out << "    ops " << std::left << std::setw(7) << label << std::right << ": " << c.total()
      << " (add/mul " << c.add_mul << ", div " << c.div << ", sqrt " << c.sqrt
      << ", transcendental " << c.transcendental << ", other " << c.other << ")\n";
}

const char* kind_name(Surface::Kind k) {
  switch (k) {
    case Surface::Kind::implicit:
      return "implicit";
    case Surface::Kind::sphere:
      return "sphere";
    case Surface::Kind::plane:
      return "plane";
  }
  return "?";
}

// Where f is evaluated: "local, origin [10000, 0, 0] (the bounds' centre; x, y, z below are
// relative to it)" or "global (x, y, z as written)".
std::string frame_text(SurfaceFrame frame, const Vec3d& origin) {
  if (frame == SurfaceFrame::global) return "global (x, y, z as written, scene coordinates)";
  return "local, origin [" + number_text(origin[0]) + ", " + number_text(origin[1]) + ", " +
         number_text(origin[2]) +
         "] (the bounds' centre): the programs below read x, y, z relative to it";
}

}  // namespace

Scene load_with_overrides(const std::string& scene_path, const std::string& expr,
                          const Overrides& overrides) {
  // A scene path that does not exist here may name an installed scene (data_dir.h).
  Scene scene =
      expr.empty() ? load_scene(resolve_data_path(scene_path)) : scene_from_expression(expr);
  apply_overrides(scene, overrides);
  return scene;
}

void print_plan(const Plan& plan, std::ostream& out) {
  out << "scene " << plan.scene_name;
  if (!plan.scene_path.empty()) out << " (" << plan.scene_path << ")";
  // Numbers as every message writes them (common/text/number_text.h): the stream's own
  // format gives six digits, so a step of 0.1234567 would be shown as another value.
  out << "\n  image " << plan.image.width << "x" << plan.image.height << ", camera eye ["
      << number_text(plan.camera.eye[0]) << ", " << number_text(plan.camera.eye[1]) << ", "
      << number_text(plan.camera.eye[2]) << "] fov_y " << number_text(plan.camera.fov_y) << "\n";
  const MarchOptions& m = plan.march;
  out << "  march: test " << name_of(m.test) << ", refine " << name_of(m.refine) << ", step "
      << number_text(m.step) << ", tolerance " << number_text(m.tolerance) << ", max_refine "
      << m.max_refine << ", max_steps " << m.max_steps << ", max_split " << m.max_split
      << ", validity_shrink " << number_text(m.validity_shrink) << "\n";
  out << "  shading: " << plan.lights.size() << " light(s), ambient "
      << number_text(plan.shading.ambient) << ", shadows " << (plan.needs_shadows() ? "on" : "off")
      << "\n";
  // Only for plans that ask, so a plain scene's plan reads as it did.
  if (plan.needs_extra_rays())
    out << "  extra rays: " << plan.image.samples << " sample(s) per pixel, secondary rays "
        << (plan.needs_secondary()
                ? "on, max_bounces " + std::to_string(plan.shading.max_bounces) +
                      ", secondary_bias " + number_text(plan.shading.secondary_bias)
                : std::string("off"))
        << "\n";
  if (!plan.params.empty()) {
    out << "  params:";
    for (const auto& p : plan.params) out << " " << p.name << " = " << number_text(p.value);
    out << "\n";
  }
  for (size_t i = 0; i < plan.surfaces.size(); ++i) {
    const PlannedSurface& ps = plan.surfaces[i];
    const Surface& s = ps.surface;
    out << "  surface " << i << " '" << s.name << "' (" << kind_name(s.kind) << ")\n";
    if (plan.needs_secondary() && s.material.passes_light_on())
      out << "    optics: reflect " << number_text(s.material.reflect) << ", refract "
          << number_text(s.material.refract) << ", ior " << number_text(s.material.ior) << "\n";
    if (s.kind != Surface::Kind::implicit) continue;
    const expr::SurfaceCode& c = ps.code;
    out << "    f          = " << c.source << "\n";
    out << "    frame      = " << frame_text(plan.march.frame, ps.frame_origin) << "\n";
    out << "    simplified = " << c.simplified << "\n";
    out << "    df/dx      = " << c.df_dx << "\n";
    out << "    df/dy      = " << c.df_dy << "\n";
    out << "    df/dz      = " << c.df_dz << "\n";
    if (plan.needs_df_dt()) out << "    df/dt      = " << c.df_dt << "\n";
    print_counts("f", c.f, out);
    if (plan.needs_df_dt()) print_counts("f+df/dt", c.f_dfdt, out);
    print_counts("grad", c.grad, out);
    if (c.ray_degree >= 0)
      out << "    along a ray: a polynomial of degree " << c.ray_degree
          << " in t (descartes applies)\n";
    else
      out << "    along a ray: not a polynomial (" << c.not_polynomial << "; descartes refused)\n";
    for (const std::string& name : interval_test_names()) {
      const std::string why = test_refusal(*parse_interval_test(name), ps);
      if (!why.empty()) out << "    test " << name << " does not apply: " << why << "\n";
    }
  }
}

namespace {

// The paths of the path table that run a generated program: what --emit accepts.
std::vector<std::string> emitting_path_names() {
  std::vector<std::string> out;
  for (const PathInfo& p : path_infos())
    if (p.emitter) out.emplace_back(p.name);
  return out;
}

// The generated source a path would compile, validated where a validator exists, so that
// `check --emit` shows exactly what the driver or NVRTC receives.
std::string emitted_source(const Plan& plan, const std::string& path, const PathOptions& options) {
  const std::optional<PathId> id = parse_path_id(path);
  const std::optional<codegen::Target> target = id ? path_info(*id).emitter : std::nullopt;
  if (!target) throw Error("path '" + path + "' runs no generated program", {}, "--emit");
  glsl::EmitOptions emit;
  emit.specialize = options.specialize;
  emit.precision = options.precision;
  emit.channels = options.channels;
  if (const auto group = glsl::parse_compute_group(options.gl_workgroup)) emit.group = *group;
  switch (*target) {
    case codegen::Target::glsl_fragment:
      return glsl::emit_checked_shader(plan, glsl::Variant::fragment, emit).text();
    case codegen::Target::glsl_compute:
      return glsl::emit_checked_shader(plan, glsl::Variant::compute, emit).text();
    case codegen::Target::cuda_kernel:
#ifdef ISOTRACE_HAVE_CUDA
      return cuda::generate_kernel_source(plan, cuda::kernel_options(cuda_options_of(options)))
          .text;
#else
      break;
#endif
  }
  throw Error("this build cannot emit '" + path + "'", {}, "--emit");
}

// `check --cubin FILE`: the CUBIN the cuda path would load, compiled by NVRTC for `arch` with
// the run's math mode and block (the module cache in front, as for a render), written whole
// or not at all; what NVRTC was given and what ptxas made of it go to `out`. A disassembler
// (scripts/kernel-sass.sh) then reads the very code the path runs, not a rebuild of it.
void write_cubin(const Plan& plan, const CheckArgs& args, std::ostream& out) {
  check_file_output(args.cubin, "--cubin");  // before NVRTC's seconds, not after
#ifdef ISOTRACE_HAVE_CUDA
  const cuda::CudaOptions cuda = cuda_options_of(args.path_options);
  const cuda::KernelOptions kernel = cuda::kernel_options(cuda);
  const cuda::CompiledKernel k = cuda::compile_kernel(cuda::generate_kernel_source(plan, kernel),
                                                      cuda::compile_options(cuda, args.arch));
  write_atomically(args.cubin, [&k](const std::string& temp) {
    std::ofstream file(temp, std::ios::binary);
    file.write(k.cubin.data(), std::streamsize(k.cubin.size()));
    file.close();
    if (!file) throw Error("could not write the CUBIN", {}, "--cubin");
  });
  out << "cubin: " << args.cubin << " (" << k.cubin.size() << " bytes, " << args.arch << ", NVRTC "
      << cuda::nvrtc_version() << (k.from_cache ? ", from the module cache" : "") << ")\n";
  out << "nvrtc options:";
  for (const std::string& o : k.options) out << " " << o;
  out << "\n";
  if (std::optional<cuda::KernelResources> r = k.resources) {
    const bool occupancy = cuda::add_occupancy(*r, args.arch, kernel.block_x * kernel.block_y);
    out << "ptxas: " << r->registers << " registers, " << r->stack_bytes << " bytes stack, "
        << r->spill_store_bytes << " / " << r->spill_load_bytes
        << " bytes spilled (stores / loads)";
    if (occupancy)
      out << "; " << r->active_warps << " of " << r->max_warps << " warps per SM for a "
          << kernel.block_x << "x" << kernel.block_y << " block (limited by " << r->limited_by
          << ")";
    out << "\n";
  } else {
    // No report (a module cached before the logs were kept, or an NVRTC that wrote none, as
    // its own cache did before --no-cache: nvrtc_compiler.cpp): say so, with what the log held.
    out << "ptxas: no report of " << cuda::kKernelName << " read from NVRTC's log (" << k.log.size()
        << " bytes" << (k.from_cache ? "; the module cache's copy" : "") << ")\n";
    for (size_t at = 0; at < k.log.size();) {
      const size_t end = std::min(k.log.find('\n', at), k.log.size());
      out << "  | " << k.log.substr(at, end - at) << "\n";
      at = end + 1;
    }
  }
#else
  (void)plan;
  (void)out;
  throw Error("this build has no cuda path (CUDA toolkit and NVRTC missing at configure time)", {},
              "--cubin");
#endif
}

// Under --precision double, what each generated-program path does with this plan: march it in
// double, or refuse it and why (codegen::precision_refusal: the very words a render throws).
void print_precision(const Plan& plan, const PathOptions& options, std::ostream& out) {
  if (options.precision == codegen::Precision::f32) return;
  out << "precision " << codegen::name_of(options.precision) << ":\n";
  out << "  cpu: marches in double\n";
  for (const PathInfo& p : path_infos()) {
    if (!p.emitter) continue;
    const std::optional<std::string> why =
        codegen::precision_refusal(plan, *p.emitter, options.precision);
    out << "  " << p.name << ": " << (why ? "refused: " + *why : std::string("marches in double"));
    if (!why && *p.emitter == codegen::Target::cuda_kernel)
      out << " (--cuda-math fast approximates float only: double arithmetic is fmad's)";
    out << "\n";
  }
}

}  // namespace

int run_check(const CheckArgs& args, std::ostream& out, std::ostream& err) {
  const Plan plan = make_plan(load_with_overrides(args.scene, args.expr, args.overrides));
  if (!args.emit.empty()) {
    out << emitted_source(plan, args.emit, args.path_options);
  } else if (!args.cubin.empty()) {
    write_cubin(plan, args, out);
  } else {
    print_plan(plan, out);
    print_precision(plan, args.path_options, out);
  }
  // The static findings are part of what `check` is for: a scene that is valid but will render
  // nothing is told so here, before anyone renders it.
  WarningReport warnings(err, args.strict);
  warnings.add(plan_warnings(plan));
  return warnings.stop("the check fails") ? WarningReport::exit_code() : 0;
}

Subcommand add_check_command(CLI::App& app) {
  struct State {
    CheckArgs args;
    MarchFlags march;
  };
  auto s = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("check", "validate a scene and print its plan");
  cmd->add_option("scene", s->args.scene, "scene file (TOML)");
  CLI::Option* expr =
      cmd->add_option("--expr", s->args.expr, "check one expression without a scene file");
  CLI::Option* emit =
      cmd->add_option("--emit", s->args.emit, "print the generated source of this path instead")
          ->check(CLI::IsMember(emitting_path_names()));
  CLI::Option* cubin =
      cmd->add_option("--cubin", s->args.cubin,
                      "cuda: compile the kernel with NVRTC (--arch, --cuda-math, --cuda-block) and "
                      "write its CUBIN to this file, for a disassembler")
          ->excludes(emit);
  cmd->add_option("--arch", s->args.arch, "with --cubin: the real architecture to compile for")
      ->needs(cubin)
      ->capture_default_str();
  add_march_flags(*cmd, s->march);
  add_path_flags(*cmd, s->args.path_options);
  add_strict_flag(*cmd, s->args.strict);
  return {cmd, [s, expr] {
            // `--expr ""` is an expression, an empty one, not a missing option.
            if (expr->count() > 0 && s->args.expr.find_first_not_of(" \t\r\n") == std::string::npos)
              throw Error("the expression is empty: give f(x, y, z), e.g. \"x^2 + y^2 + z^2 - 1\"",
                          {}, "expr.f");
            if (s->args.scene.empty() == s->args.expr.empty())
              throw Error("give either a scene file or --expr", {}, "check");
            s->args.overrides = s->march.resolved();
            return run_check(s->args, std::cout);
          }};
}

}  // namespace isotrace
