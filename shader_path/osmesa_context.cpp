// Headless GL on the CPU through OSMesa (docs/platform-notes.md "OSMesa"). libOSMesa is opened at
// run time rather than linked: it exports every gl* symbol, as glvnd's libOpenGL does, and keeping
// it out of the link keeps the two from resolving each other's symbols. It also means a GPU host
// without Mesa runs the same binary and simply reports this back end as unavailable.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>

#include "common/error.h"
#include "shader_path/gl_context.h"

namespace isotrace::gl {

namespace {

struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
  decltype(&OSMesaGetCurrentContext) current = nullptr;
};

// Opened once and never closed: unloading Mesa (and the LLVM it pulls in) while the process
// lives is not safe.
const OsmesaApi& osmesa_api() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    void* library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library) throw Error("osmesa: libOSMesa.so.8 not found (" + std::string(dlerror()) + ")");
    a.create = reinterpret_cast<decltype(a.create)>(dlsym(library, "OSMesaCreateContextAttribs"));
    a.make_current =
        reinterpret_cast<decltype(a.make_current)>(dlsym(library, "OSMesaMakeCurrent"));
    a.destroy = reinterpret_cast<decltype(a.destroy)>(dlsym(library, "OSMesaDestroyContext"));
    a.get_proc = reinterpret_cast<decltype(a.get_proc)>(dlsym(library, "OSMesaGetProcAddress"));
    a.current = reinterpret_cast<decltype(a.current)>(dlsym(library, "OSMesaGetCurrentContext"));
    if (!a.create || !a.make_current || !a.destroy || !a.get_proc || !a.current) {
      throw Error("osmesa: libOSMesa.so.8 lacks OSMesaCreateContextAttribs");
    }
    return a;
  }();
  return api;
}

Proc osmesa_get_proc(const char* name) {
  return osmesa_api().get_proc(name);
}

class OsmesaContext final : public Context {
 public:
  OsmesaContext() : Context("osmesa") {
    const OsmesaApi& api = osmesa_api();
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = api.create(attributes, nullptr);
    // osmesa.h: "null is returned if the version/profile is not supported".
    if (!context_) throw Error("osmesa: no GL 4.5 core context (OSMesaCreateContextAttribs)");
    bind();
    finish_setup(&osmesa_get_proc, "OSMesa");
  }
  ~OsmesaContext() override {
    const OsmesaApi& api = osmesa_api();
    if (api.current() == context_) api.make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    api.destroy(context_);
  }

 protected:
  // Rendering goes to framebuffer objects; the 1x1 colour buffer only satisfies
  // OSMesaMakeCurrent, which needs a buffer that outlives the context.
  void bind() override {
    if (!osmesa_api().make_current(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error("osmesa: OSMesaMakeCurrent failed");
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char pixel_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context() {
  return std::make_unique<OsmesaContext>();
}

}  // namespace isotrace::gl
