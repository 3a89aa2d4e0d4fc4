// Headless GL through EGL's device platform (docs/platform-notes.md "EGL, headless"). On a GPU host
// the NVIDIA device comes first, lowest CUDA ordinal first, so that GL and CUDA land on the same
// card (interop fails otherwise); elsewhere Mesa's software device gives llvmpipe.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "shader_path/gl_context.h"

namespace isotrace::gl {

namespace {

std::string egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default: {
      char text[32];
      std::snprintf(text, sizeof text, "EGL error 0x%04x", unsigned(error));
      return text;
    }
  }
}

// The one check every EGL call goes through: a false result becomes the call's name and
// eglGetError's reason, to be collected per device.
struct EglFailure {
  std::string what;
};
void egl_check(EGLBoolean ok, const char* call) {
  if (!ok) throw EglFailure{std::string(call) + " failed: " + egl_error_name(eglGetError())};
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

template <class F>
F egl_proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

struct Candidate {
  EGLDeviceEXT device;
  int index;          // in eglQueryDevicesEXT's order
  int cuda = -1;      // CUDA ordinal, NVIDIA devices only
  std::string label;  // for the device() string and error messages
};

// A device's display is one per process and every context on it dies with eglTerminate, so the
// display is terminated only when its last context goes. Terminating it at all matters: the
// NVIDIA driver has been seen to crash at exit when a display is left initialised.
std::mutex& display_mutex() {
  static std::mutex m;
  return m;
}
std::map<EGLDisplay, int>& display_users() {
  static std::map<EGLDisplay, int> users;
  return users;
}
#if defined(__SANITIZE_ADDRESS__)
#define ISOTRACE_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISOTRACE_UNDER_ASAN 1
#endif
#endif

// Under AddressSanitizer only. Mesa unloads its DRI driver at eglTerminate (and loads it afresh
// at the next eglInitialize) without freeing what the driver's globals hold. LeakSanitizer looks
// at exit, finds that memory referenced from nowhere and reports it from "<unknown module>" (the
// driver is gone), which neither a reader nor a suppression can name: every test that used EGL
// failed so. One more reference to every loaded *_dri.so, never dropped, keeps the driver mapped
// until exit: what its globals hold stays reachable, and a real leak inside it would be named.
// Other builds leave the driver's lifetime to Mesa (tests/sanitizers/lsan.supp has the rest).
void keep_dri_drivers_mapped_for_leak_reports() {
#if defined(ISOTRACE_UNDER_ASAN)
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const std::string_view name = info->dlpi_name ? info->dlpi_name : "";
        if (name.ends_with("_dri.so"))
          static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
      },
      &drivers);
  // Outside the iteration: dl_iterate_phdr holds the loader's lock, and dlopen may want it.
  for (const std::string& driver : drivers)
    dlopen(driver.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

void retain_display(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_mutex());
  ++display_users()[display];
}
void release_display(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_mutex());
  auto found = display_users().find(display);
  if (found == display_users().end()) return;
  if (--found->second > 0) return;
  display_users().erase(found);
  eglTerminate(display);
  eglReleaseThread();
}

class EglContext final : public Context {
 public:
  // pbuffer_width x pbuffer_height > 0: the context draws into a pbuffer of that size, its
  // default framebuffer (the offscreen viewer); otherwise it is surfaceless where it can be.
  EglContext(int pbuffer_width, int pbuffer_height)
      : Context("egl"), pbuffer_width_(pbuffer_width), pbuffer_height_(pbuffer_height) {}
  ~EglContext() override {
    if (display_ == EGL_NO_DISPLAY) return;
    if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    release_display(display_);
  }

  // Builds a surfaceless 4.5 core context on one device (a 1x1 pbuffer where surfaceless
  // contexts are missing). Throws EglFailure saying which step failed.
  void open(const Candidate& c, PFNEGLGETPLATFORMDISPLAYEXTPROC get_display) {
    display_ = get_display(EGL_PLATFORM_DEVICE_EXT, c.device, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw EglFailure{"eglGetPlatformDisplayEXT gave no display"};
    EGLint major = 0, minor = 0;
    egl_check(eglInitialize(display_, &major, &minor), "eglInitialize");
    keep_dri_drivers_mapped_for_leak_reports();
    retain_display(display_);
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    const bool pbuffer = pbuffer_width_ > 0 && pbuffer_height_ > 0;
    const bool surfaceless = !pbuffer && has_extension(extensions, "EGL_KHR_surfaceless_context");
    egl_check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!surfaceless || !has_extension(extensions, "EGL_KHR_no_config_context")) {
      // 8 bits a channel: the offscreen viewer's screenshot reads this framebuffer back.
      const EGLint wanted[] = {EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_NONE};
      EGLint count = 0;
      egl_check(eglChooseConfig(display_, wanted, &config, 1, &count), "eglChooseConfig");
      if (count < 1) throw EglFailure{"no EGL config renders OpenGL into a pbuffer"};
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      throw EglFailure{"no GL 4.5 core context (" + egl_error_name(eglGetError()) + ")"};
    }
    if (!surfaceless) {
      const EGLint size[] = {EGL_WIDTH, pbuffer ? pbuffer_width_ : 1, EGL_HEIGHT,
                             pbuffer ? pbuffer_height_ : 1, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config, size);
      if (surface_ == EGL_NO_SURFACE) {
        throw EglFailure{"eglCreatePbufferSurface failed: " + egl_error_name(eglGetError())};
      }
    }
    bind();
    char version[16];
    std::snprintf(version, sizeof version, "%d.%d", int(major), int(minor));
    finish_setup(reinterpret_cast<ProcLoader>(&eglGetProcAddress), c.label + ", EGL " + version);
  }

 protected:
  void bind() override {
    egl_check(eglBindAPI(EGL_OPENGL_API), "eglBindAPI(EGL_OPENGL_API)");
    egl_check(eglMakeCurrent(display_, surface_, surface_, context_), "eglMakeCurrent");
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  int pbuffer_width_ = 0, pbuffer_height_ = 0;
};

std::vector<Candidate> list_devices(PFNEGLQUERYDEVICESEXTPROC query_devices,
                                    PFNEGLQUERYDEVICESTRINGEXTPROC query_string,
                                    PFNEGLQUERYDEVICEATTRIBEXTPROC query_attrib) {
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!query_devices(16, devices, &count)) return {};
  std::vector<Candidate> out;
  for (int i = 0; i < count; ++i) {
    Candidate c{devices[i], i, -1, {}};
    const char* extensions = query_string ? query_string(devices[i], EGL_EXTENSIONS) : nullptr;
    EGLAttrib ordinal = -1;
    if (has_extension(extensions, "EGL_NV_device_cuda") && query_attrib &&
        query_attrib(devices[i], EGL_CUDA_DEVICE_NV, &ordinal)) {
      c.cuda = int(ordinal);
    }
    c.label = "EGL device " + std::to_string(i) + " of " + std::to_string(count);
    if (c.cuda >= 0) {
      c.label += " (NVIDIA, CUDA device " + std::to_string(c.cuda) + ")";
    } else if (has_extension(extensions, "EGL_MESA_device_software")) {
      c.label += " (Mesa software)";
    }
    out.push_back(c);
  }
  // NVIDIA first, by CUDA ordinal; the rest keep EGL's order.
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    const bool na = a.cuda >= 0, nb = b.cuda >= 0;
    if (na != nb) return na;
    return na && a.cuda < b.cuda;
  });
  return out;
}

// The candidates --device N allows. NVIDIA devices are matched by CUDA ordinal, so that GL and
// CUDA land on the same card (interop and the floors' peaks need that); where no EGL device is
// NVIDIA's (Mesa alone), N is the place in EGL's own order. -1 keeps every candidate.
std::vector<Candidate> chosen_device(const std::vector<Candidate>& all, int device) {
  if (device < 0) return all;
  std::vector<Candidate> out;
  std::string cuda_ordinals;
  for (const Candidate& c : all)
    if (c.cuda >= 0) {
      cuda_ordinals += (cuda_ordinals.empty() ? "" : ", ") + std::to_string(c.cuda);
      if (c.cuda == device) out.push_back(c);
    }
  if (!cuda_ordinals.empty()) {
    if (out.empty())
      throw Error("egl: no EGL device is CUDA device " + std::to_string(device) +
                      " (EGL's NVIDIA devices are CUDA devices " + cuda_ordinals + ")",
                  {}, "--device");
    return out;
  }
  for (const Candidate& c : all)
    if (c.index == device) out.push_back(c);
  if (out.empty())
    throw Error("egl: no EGL device " + std::to_string(device) + " (there are " +
                    std::to_string(all.size()) + ", none of them NVIDIA's)",
                {}, "--device");
  return out;
}

}  // namespace

std::unique_ptr<Context> create_egl_context(int pbuffer_width, int pbuffer_height, int device) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration") &&
      !has_extension(client, "EGL_EXT_device_base")) {
    throw Error("egl: no EGL device enumeration (EGL_EXT_device_enumeration missing)");
  }
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto query_attrib = egl_proc<PFNEGLQUERYDEVICEATTRIBEXTPROC>("eglQueryDeviceAttribEXT");
  auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!query_devices || !get_display) throw Error("egl: eglQueryDevicesEXT is missing");

  const std::vector<Candidate> candidates =
      chosen_device(list_devices(query_devices, query_string, query_attrib), device);
  if (candidates.empty()) throw Error("egl: no EGL device");
  std::string why;
  for (const Candidate& c : candidates) {
    auto context = std::make_unique<EglContext>(pbuffer_width, pbuffer_height);
    try {
      context->open(c, get_display);
      return context;
    } catch (const EglFailure& f) {
      why += (why.empty() ? "" : "; ") + c.label + ": " + f.what;
    } catch (const Error& e) {
      why += (why.empty() ? "" : "; ") + c.label + ": " + e.message();
    }
  }
  throw Error("egl: no EGL device gives GL 4.5 core (" + why + ")");
}

}  // namespace isotrace::gl
