#include "shader_path/glsl_validate.h"

#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>

#include <cstdlib>
#include <memory>
#include <mutex>

namespace isotrace::glsl {

namespace {

// glslang wants one process-wide initialisation; it is finalised at exit.
void start_glslang() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang_initialize_process();
    std::atexit([] { glslang_finalize_process(); });
  });
}

glslang_stage_t glslang_stage(Stage stage) {
  switch (stage) {
    case Stage::vertex:
      return GLSLANG_STAGE_VERTEX;
    case Stage::fragment:
      return GLSLANG_STAGE_FRAGMENT;
    case Stage::compute:
      return GLSLANG_STAGE_COMPUTE;
  }
  return GLSLANG_STAGE_FRAGMENT;
}

struct ShaderDeleter {
  void operator()(glslang_shader_t* s) const { glslang_shader_delete(s); }
};
struct ProgramDeleter {
  void operator()(glslang_program_t* p) const { glslang_program_delete(p); }
};

std::string text_of(const char* log) {
  return log ? log : "";
}

}  // namespace

std::vector<Diagnostic> parse_glslang_log(std::string_view log) {
  std::vector<Diagnostic> out;
  size_t start = 0;
  while (start < log.size()) {
    size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    std::string_view line = log.substr(start, end - start);
    start = end + 1;
    constexpr std::string_view kError = "ERROR: ";
    if (line.substr(0, kError.size()) != kError) continue;
    line.remove_prefix(kError.size());
    Diagnostic d;
    // "0:LINE: message" names a place; "1 compilation errors." and linker errors do not.
    const size_t first = line.find(':');
    const size_t second = first == std::string_view::npos ? first : line.find(':', first + 1);
    if (second != std::string_view::npos && first > 0) {
      const std::string number(line.substr(first + 1, second - first - 1));
      char* rest = nullptr;
      const long value = std::strtol(number.c_str(), &rest, 10);
      if (!number.empty() && rest && *rest == '\0') {
        d.line = int(value);
        line.remove_prefix(second + 1);
      }
    }
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.remove_suffix(1);
    if (d.line == 0 && line.find("compilation errors") != std::string_view::npos) continue;
    d.message = std::string(line);
    out.push_back(std::move(d));
  }
  return out;
}

Validation validate(std::string_view source, Stage stage) {
  start_glslang();
  const std::string code(source);
  glslang_input_t input{};
  input.language = GLSLANG_SOURCE_GLSL;
  input.stage = glslang_stage(stage);
  input.client = GLSLANG_CLIENT_NONE;
  input.target_language = GLSLANG_TARGET_NONE;
  input.code = code.c_str();
  input.default_version = 450;
  input.default_profile = GLSLANG_CORE_PROFILE;
  input.force_default_version_and_profile = 0;
  input.forward_compatible = 0;
  input.messages = GLSLANG_MSG_DEFAULT_BIT;
  input.resource = glslang_default_resource();

  Validation v;
  std::unique_ptr<glslang_shader_t, ShaderDeleter> shader(glslang_shader_create(&input));
  if (!shader) {
    v.log = "glslang_shader_create failed";
    v.errors.push_back({0, v.log});
    return v;
  }
  const bool parsed =
      glslang_shader_preprocess(shader.get(), &input) && glslang_shader_parse(shader.get(), &input);
  v.log = text_of(glslang_shader_get_info_log(shader.get()));
  if (parsed) {
    // Linking one stage still finds what parsing cannot: a function declared and never
    // defined, a missing main, resource limits.
    std::unique_ptr<glslang_program_t, ProgramDeleter> program(glslang_program_create());
    glslang_program_add_shader(program.get(), shader.get());
    if (!glslang_program_link(program.get(), GLSLANG_MSG_DEFAULT_BIT)) {
      v.log += text_of(glslang_program_get_info_log(program.get()));
      v.errors = parse_glslang_log(v.log);
      if (v.errors.empty()) v.errors.push_back({0, "glslang could not link the shader"});
      return v;
    }
    v.ok = true;
    return v;
  }
  v.errors = parse_glslang_log(v.log);
  if (v.errors.empty()) v.errors.push_back({0, "glslang rejected the shader"});
  return v;
}

}  // namespace isotrace::glsl
