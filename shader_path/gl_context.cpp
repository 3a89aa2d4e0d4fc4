#include "shader_path/gl_context.h"

#include <glad/gl.h>

#include "common/error.h"

namespace isotrace::gl {

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "auto") return Backend::automatic;
  if (name == "egl") return Backend::egl;
  if (name == "osmesa") return Backend::osmesa;
  return std::nullopt;
}

std::string_view name_of(Backend backend) {
  switch (backend) {
    case Backend::automatic:
      return "auto";
    case Backend::egl:
      return "egl";
    case Backend::osmesa:
      return "osmesa";
  }
  return "?";
}

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

void Context::make_current() {
  bind();
  gladLoadGL(reinterpret_cast<GLADloadfunc>(loader_));
}

bool Context::is_nvidia() const {
  return renderer_.find("NVIDIA") != std::string::npos;
}

void Context::finish_setup(ProcLoader loader, std::string device) {
  loader_ = loader;
  device_ = std::move(device);
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (version == 0) throw Error(backend_ + ": GL entry points could not be loaded");
  renderer_ = gl_string(GL_RENDERER);
  version_ = gl_string(GL_VERSION);
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
    throw Error(backend_ + ": no GL 4.5 (the context offers " + version_ + " on " + renderer_ +
                ")");
  }
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (!(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
    throw Error(backend_ + ": no GL 4.5 core profile (got " + version_ + ")");
  }
}

std::unique_ptr<Context> create_headless_context(Backend backend, int device) {
  switch (backend) {
    case Backend::egl:
      return create_egl_context(0, 0, device);
    case Backend::osmesa:
      return create_osmesa_context();
    case Backend::automatic:
      break;
  }
  // A GPU asked for by number is EGL's to give: OSMesa in its place would run on the CPU.
  if (device >= 0) return create_egl_context(0, 0, device);
  std::string why;
  try {
    return create_egl_context();
  } catch (const Error& e) {
    why = e.message();
  }
  try {
    return create_osmesa_context();
  } catch (const Error& e) {
    throw Error(why + "; " + e.message());
  }
}

}  // namespace isotrace::gl
