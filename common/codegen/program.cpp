// describe_program: what a plan's GPU program holds, decided once for every dialect.
#include "common/codegen/program.h"

#include <algorithm>

#include "common/codegen/program_data.h"
#include "common/device_scene.h"
#include "common/error.h"

namespace isotrace::codegen {
namespace {

bool starts_with(const std::string& text, std::string_view prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// The options of Plan::options() whose values reach the program as data under the runtime
// policy. The rest decide the code itself (the interval test, the refiner, an implicit
// surface's expression, the split depth, whether shadow rays exist) and are compiled in under
// either policy.
bool is_data_option(const std::string& key, const std::string& value) {
  if (key == "march.test" || key == "march.refine" || key == "march.max_split" ||
      key == "shading.shadows" || key == "shading.max_bounces")
    return false;
  if (starts_with(key, "surface[") && starts_with(value, "f = ")) return false;
  return true;
}

}  // namespace

GpuProgram describe_program(const Plan& plan, const ProgramOptions& options) {
  GpuProgram p;
  p.options = options;
  if (options.target == Target::glsl_fragment) p.options.group_x = p.options.group_y = 1;
  p.scene_name = plan.scene_name;
  p.scene_path = plan.scene_path;
  for (const auto& [key, value] : plan.options()) {
    if (key == "scene" || key == "scene.path") continue;  // in the header's first line
    const bool data = is_data_option(key, value);
    if (data && options.specialize == Specialization::runtime)
      p.at_run_time.emplace_back(key, value);
    else
      p.compiled_in.emplace_back(key, value);
  }

  SceneDataOptions scene_options;
  scene_options.highlight_invalid = options.highlight_invalid;
  p.scene = make_scene_data<float>(plan, scene_options);  // checks the core's fixed limits
  const Precision precision = options.precision;
  // A double program's values are the double SceneData's, made from the plan in double as the
  // cpu path's are: rounding them through float first would lose what double is for.
  p.scene_value = precision == Precision::f64
                      ? scene_data_value(make_scene_data<double>(plan, scene_options))
                      : scene_data_value(p.scene);
  p.params_type = param_data_type(plan.params, precision);
  p.params_value = param_data_value(plan.params, precision);
  p.param_names = plan.param_names();

  for (size_t k = 0; k < plan.surfaces.size(); ++k)
    if (plan.surfaces[k].surface.kind == Surface::Kind::implicit)
      p.surfaces.push_back({int(k), &plan.surfaces[k]});

  p.core.test = plan.march.test;
  p.core.refine = plan.march.refine;
  p.core.df_dt = plan.needs_df_dt();
  p.core.samples_df_dt = plan.samples_df_dt();
  p.core.range = plan.needs_range();
  p.core.affine = plan.needs_affine();
  p.core.slope_range = plan.needs_slope_range();
  p.core.ray_poly = plan.needs_ray_poly();
  p.core.fixed_step = traits_of(plan.march.test).fixed_step;
  p.core.shadows = plan.needs_shadows();
  p.core.split_depth = plan.march.max_split;
  if (plan.needs_extra_rays()) {
    p.core.extra_rays = true;
    p.extra_rays = make_extra_rays_data<float>(plan);  // checks the core's caps
    p.core.bounce_depth = p.extra_rays.max_bounces;
    p.extra_rays_value =
        precision == Precision::f64
            ? extra_rays_data_value(make_extra_rays_data<double>(plan), int(plan.surfaces.size()))
            : extra_rays_data_value(p.extra_rays, int(plan.surfaces.size()));
  }
  return p;
}

DataTypeRef glsl_uniform_block_type(const GpuProgram& program) {
  const Precision precision = program.options.precision;
  // In the order the program declares them (print_program.cpp), the scene last.
  std::vector<DataField> fields;
  if (program.params_type) fields.push_back({kParamsSymbol, program.params_type, ""});
  if (program.core.extra_rays)
    fields.push_back({kExtraRaysSymbol, extra_rays_data_type_of_core(precision), ""});
  fields.push_back({kSceneSymbol, scene_data_type_of_core(precision), ""});
  DataTypeRef block = record_type(kUniformBlock, std::move(fields), false);
  if (vector_tail_followed(*block))
    throw Error("internal: uniform block " + std::string(kUniformBlock) +
                " has a member after an array of records that ends in a vector");
  return block;
}

std::vector<std::byte> glsl_uniform_block(const GpuProgram& program) {
  std::vector<DataValue> parts;
  if (program.params_type) parts.push_back(program.params_value);
  if (program.core.extra_rays) parts.push_back(program.extra_rays_value);
  parts.push_back(program.scene_value);
  std::vector<std::byte> out;
  pack(*glsl_uniform_block_type(program), parts_value(std::move(parts)), LayoutRule::std140, out);
  return out;
}

std::vector<std::byte> cuda_scene_bytes(const GpuProgram& program) {
  std::vector<std::byte> out;
  pack(*scene_data_type_of_core(program.options.precision), program.scene_value, LayoutRule::c,
       out);
  return out;
}

std::vector<std::byte> cuda_param_bytes(const GpuProgram& program) {
  std::vector<std::byte> out;
  if (program.params_type) pack(*program.params_type, program.params_value, LayoutRule::c, out);
  return out;
}

std::vector<std::byte> cuda_extra_rays_bytes(const GpuProgram& program) {
  std::vector<std::byte> out;
  if (program.core.extra_rays)
    pack(*extra_rays_data_type_of_core(program.options.precision), program.extra_rays_value,
         LayoutRule::c, out);
  return out;
}

}  // namespace isotrace::codegen
