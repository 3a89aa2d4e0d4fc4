// glslang checks every generated shader before the driver sees it (docs/platform-notes.md
// "glslang"): a driver's log differs from vendor to vendor, glslang's does not, so an error can
// always be traced back to a line of the generated source and from there to the surface that
// produced it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace isotrace::glsl {

enum class Stage { vertex, fragment, compute };

struct Diagnostic {
  int line = 0;         // 1-based line of the source; 0 when glslang named none
  std::string message;  // glslang's text after "ERROR: 0:LINE:"
};

struct Validation {
  bool ok = false;
  std::vector<Diagnostic> errors;
  std::string log;  // glslang's whole info log
};

// Preprocesses, parses and links one stage as plain GLSL 450 core (GLSLANG_CLIENT_NONE: the
// GL-SPIR-V rules would reject plain `uniform vec3 eye;`). Never throws for bad GLSL.
Validation validate(std::string_view source, Stage stage);

// "ERROR: 0:12: 'foo' : undeclared identifier" lines of a glslang log, as diagnostics.
std::vector<Diagnostic> parse_glslang_log(std::string_view log);

}  // namespace isotrace::glsl
