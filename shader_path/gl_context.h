// A current OpenGL 4.5 core context from one of three back ends: EGL's device platform
// (headless; the NVIDIA GPU where there is one, Mesa's llvmpipe otherwise), OSMesa (headless,
// CPU only), or a GLFW window (for the viewer). Each renders into its own framebuffer objects,
// so none of them needs a default framebuffer of the image's size.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace isotrace::gl {

enum class Backend { automatic, egl, osmesa };

std::optional<Backend> parse_backend(std::string_view name);  // "auto" | "egl" | "osmesa"
std::string_view name_of(Backend backend);

// The proc-address signature shared by eglGetProcAddress, OSMesaGetProcAddress and
// glfwGetProcAddress (each returns a plain function pointer for a GL name).
using Proc = void (*)();
using ProcLoader = Proc (*)(const char* name);

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes this context current on the calling thread and points glad's entry points at it.
  // glad's pointers are process-wide, and EGL and OSMesa hand out different ones, so the
  // pointers are reloaded whenever a context becomes current.
  void make_current();

  const std::string& backend() const { return backend_; }    // "egl", "osmesa", "glfw"
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION
  const std::string& device() const { return device_; }      // how the back end chose it
  bool is_nvidia() const;                                    // the NVIDIA driver renders

 protected:
  explicit Context(std::string backend) : backend_(std::move(backend)) {}
  // Loads GL through `loader`, checks for 4.5 core and reads the renderer strings. Called by
  // the back ends once their context is current. Throws isotrace::Error ("no GL 4.5 ...").
  void finish_setup(ProcLoader loader, std::string device);
  virtual void bind() = 0;  // the back end's own make-current

 private:
  std::string backend_, renderer_, version_, device_;
  ProcLoader loader_ = nullptr;
};

// A headless context. `automatic` tries EGL, then OSMesa. A back end that cannot give a
// GL 4.5 core context throws isotrace::Error with one line saying why
// ("egl: no EGL device gives GL 4.5 core (...); osmesa: libOSMesa.so.8 not found").
// `device` >= 0 (--device) asks EGL for that GPU and no other (egl_context.cpp says how it is
// found); OSMesa, which has no devices, is then not tried in its place. -1: the first that works.
std::unique_ptr<Context> create_headless_context(Backend backend, int device = -1);

// The back ends, for callers that want one in particular.
// With a size, the EGL context renders into a pbuffer of that size, which is then its default
// framebuffer (framebuffer 0): what `isotrace view --offscreen` draws its window into.
std::unique_ptr<Context> create_egl_context(int pbuffer_width = 0, int pbuffer_height = 0,
                                            int device = -1);
std::unique_ptr<Context> create_osmesa_context();

}  // namespace isotrace::gl
