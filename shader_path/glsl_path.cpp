#include "shader_path/glsl_path.h"

#include <map>
#include <mutex>

namespace isotrace {

GlslPath::GlslPath(GlslPathOptions options)
    : options_(options), context_(gl::create_headless_context(options.backend, options.device)) {}

GlslPath::~GlslPath() {
  // The GL objects belong to this path's context: make it current before deleting them.
  if (renderer_ && context_) {
    try {
      context_->make_current();
    } catch (const Error&) {
      return;  // the context is gone; so are its objects
    }
  }
  renderer_.reset();
}

std::string GlslPath::name() const {
  return std::string(glsl::name_of(options_.variant));
}

std::string GlslPath::device() const {
  return context_->renderer();
}

std::string GlslPath::last_shader_source() const {
  return renderer_ ? renderer_->source() : std::string();
}

int GlslPath::programs_built() const {
  return renderer_ ? renderer_->programs_built() : 0;
}

RenderResult GlslPath::render(const Plan& plan, const RenderRequest& request) {
  context_->make_current();
  if (!renderer_) {
    glsl::RendererOptions o;
    o.variant = options_.variant;
    o.emit.group = options_.group;
    o.emit.specialize = options_.specialize;
    o.emit.precision = options_.precision;
    o.emit.channels = options_.channels;
    o.emit.count_samples_only = options_.count_samples_only;
    o.emit.highlight_invalid = options_.highlight_invalid;
    o.timer_depth = options_.timer_depth;
    renderer_ = std::make_unique<glsl::GlslRenderer>(o, *context_);
  }
  return renderer_->render(plan, request);
}

std::optional<std::string> glsl_unavailable_reason(gl::Backend backend, int device) {
  static std::mutex mutex;
  static std::map<std::pair<gl::Backend, int>, std::optional<std::string>> known;
  std::lock_guard<std::mutex> lock(mutex);
  const auto found = known.find({backend, device});
  if (found != known.end()) return found->second;
  std::optional<std::string> why;
  try {
    gl::create_headless_context(backend, device);
  } catch (const Error& e) {
    why = e.message();
  }
  known[{backend, device}] = why;
  return why;
}

}  // namespace isotrace
