#include "shader_path/glsl_templates.h"

#include <string>

#include "common/error.h"

namespace isotrace::glsl {

std::string_view glsl_template(std::string_view name) {
  for (const GlslTemplate& t : all_templates()) {
    if (t.name == name) return t.view();
  }
  throw Error("GLSL template '" + std::string(name) + "' is not embedded in this build");
}

}  // namespace isotrace::glsl
