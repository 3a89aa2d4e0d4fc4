// The hand-written GLSL of the marcher (shader_path/templates/*.glsl), embedded at build time
// by common/embed_text_files.cmake. The emitter splices generated code between them.
#pragma once

#include <span>
#include <string_view>

#include "common/embedded_text.h"

namespace isotrace::glsl {

// Named by its file name, e.g. "march.glsl".
using GlslTemplate = EmbeddedText;

std::span<const GlslTemplate> all_templates();

// The template of that file name; throws isotrace::Error naming it when it is missing.
std::string_view glsl_template(std::string_view name);

}  // namespace isotrace::glsl
