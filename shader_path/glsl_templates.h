// The hand-written GLSL of the marcher (shader_path/templates/*.glsl), embedded at build time
// by shader_path/embed_templates.cmake. The emitter splices generated code between them.
#pragma once

#include <span>
#include <string_view>

namespace isotrace::glsl {

struct GlslTemplate {
  std::string_view name;  // file name, e.g. "march.glsl"
  std::string_view text;  // its exact bytes
};

std::span<const GlslTemplate> all_templates();

// The template of that file name; throws isotrace::Error naming it when it is missing.
std::string_view glsl_template(std::string_view name);

}  // namespace isotrace::glsl
