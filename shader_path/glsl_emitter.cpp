#include "shader_path/glsl_emitter.h"

#include "common/codegen/templates.h"
#include "common/path_ids.h"
#include "common/size_text.h"

namespace isotrace::glsl {

namespace {

std::string quoted_expression(const Surface& s) {
  return "(f = \"" + codegen::one_line(s.f) + "\")";
}

}  // namespace

std::string_view name_of(Variant variant) {
  return path_info(variant == Variant::fragment ? PathId::glsl : PathId::glsl_compute).name;
}

codegen::Target target_of(Variant variant) {
  return variant == Variant::fragment ? codegen::Target::glsl_fragment
                                      : codegen::Target::glsl_compute;
}

Stage stage_of(Variant variant) {
  return variant == Variant::fragment ? Stage::fragment : Stage::compute;
}

std::optional<ComputeGroup> parse_compute_group(std::string_view text) {
  const auto size = parse_group_size(text);
  if (!size) return std::nullopt;
  return ComputeGroup{size->first, size->second};
}

codegen::GpuProgram describe_shader(const Plan& plan, Variant variant, const EmitOptions& options) {
  codegen::ProgramOptions o;
  o.target = target_of(variant);
  o.specialize = options.specialize;
  o.precision = options.precision;
  o.group_x = options.group.x;
  o.group_y = options.group.y;
  o.highlight_invalid = options.highlight_invalid;
  o.channels = options.channels;
  o.count_samples_only = options.count_samples_only;
  return codegen::describe_program(plan, o);
}

codegen::ProgramText emit_shader(const Plan& plan, Variant variant, const EmitOptions& options) {
  return codegen::print_program(describe_shader(plan, variant, options));
}

codegen::ProgramText emit_fullscreen_vertex_shader() {
  codegen::ProgramText out;
  out.append(codegen::template_text("glsl/fullscreen_triangle.glsl"),
             "glsl/fullscreen_triangle.glsl");
  return out;
}

Error shader_error(const Plan& plan, const codegen::ProgramText& source, Variant variant,
                   const std::vector<Diagnostic>& errors, std::string_view checker) {
  const Diagnostic first = errors.empty() ? Diagnostic{0, "unknown error"} : errors.front();
  const codegen::SourceSection* section = first.line > 0 ? source.section_at(first.line) : nullptr;
  std::string where_in_source;
  if (first.line > 0) {
    where_in_source =
        "generated line " + std::to_string(first.line) + " `" + source.line(first.line) + "`: ";
  }
  const std::string more =
      errors.size() > 1 ? " (and " + std::to_string(errors.size() - 1) + " more)" : "";
  const std::string what = std::string(checker) + ": " + first.message + more;
  const std::string path(name_of(variant));
  if (section && section->surface >= 0 && size_t(section->surface) < plan.surfaces.size()) {
    const Surface& s = plan.surfaces[size_t(section->surface)].surface;
    return Error("surface '" + s.name + "' " + quoted_expression(s) + ": the generated " + path +
                     " shader does not compile: " + where_in_source + what,
                 s.f_where, s.name + ".f");
  }
  const std::string origin = section ? " (in " + section->origin + ")" : "";
  return Error(
      "the generated " + path + " shader does not compile" + origin + ": " + where_in_source + what,
      SourceLocation{plan.scene_path, 0, 0}, "glsl");
}

codegen::ProgramText emit_checked_shader(const Plan& plan, Variant variant,
                                         const EmitOptions& options) {
  codegen::ProgramText source = emit_shader(plan, variant, options);
  const Validation v = validate(source.text(), stage_of(variant));
  if (!v.ok) throw shader_error(plan, source, variant, v.errors, "glslang");
  return source;
}

}  // namespace isotrace::glsl
