// An EGL failure injected under the real driver, for tests that run the `isotrace` binary:
// LD_PRELOADed, it stands in front of libEGL's eglCreateContext and eglMakeCurrent and makes
// the Nth call of one of them fail with the error a GPU gives when it runs out of memory
// (EGL_BAD_ALLOC) or loses the context (EGL_CONTEXT_LOST, after a reset). Every other call
// goes through to the real library (dlsym RTLD_NEXT), so the paths that are not hit run as
// usual on Mesa's llvmpipe.
//
//   ISOTRACE_FAKE_EGL_FAIL=eglCreateContext:2:EGL_BAD_ALLOC
//   ISOTRACE_FAKE_EGL_FAIL=eglMakeCurrent:3:EGL_CONTEXT_LOST
#include <EGL/egl.h>
#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

struct Plan {
  std::string call;
  int nth = 0;
  EGLint error = EGL_BAD_ALLOC;
};

const Plan& plan() {
  static const Plan p = [] {
    Plan out;
    const char* text = std::getenv("ISOTRACE_FAKE_EGL_FAIL");
    if (!text) return out;
    const std::string s = text;
    const size_t a = s.find(':'), b = s.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) return out;
    out.call = s.substr(0, a);
    out.nth = std::atoi(s.substr(a + 1, b - a - 1).c_str());
    out.error = s.substr(b + 1) == "EGL_CONTEXT_LOST" ? EGL_CONTEXT_LOST : EGL_BAD_ALLOC;
    return out;
  }();
  return p;
}

std::atomic<int> g_calls_create{0}, g_calls_make_current{0};
thread_local EGLint g_pending_error = EGL_SUCCESS;

bool fails_now(const char* call, std::atomic<int>& count) {
  const int n = ++count;
  if (plan().call != call || n != plan().nth) return false;
  g_pending_error = plan().error;
  return true;
}

template <class F>
F real(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

EGLContext eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext share,
                            const EGLint* attributes) {
  if (fails_now("eglCreateContext", g_calls_create)) return EGL_NO_CONTEXT;
  static const auto next = real<decltype(&eglCreateContext)>("eglCreateContext");
  return next(dpy, config, share, attributes);
}

EGLBoolean eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx) {
  // Releasing a context (EGL_NO_CONTEXT) is clean-up, never the injected failure.
  if (ctx != EGL_NO_CONTEXT && fails_now("eglMakeCurrent", g_calls_make_current)) return EGL_FALSE;
  static const auto next = real<decltype(&eglMakeCurrent)>("eglMakeCurrent");
  return next(dpy, draw, read, ctx);
}

EGLint eglGetError(void) {
  if (g_pending_error != EGL_SUCCESS) {
    const EGLint e = g_pending_error;
    g_pending_error = EGL_SUCCESS;
    return e;
  }
  static const auto next = real<decltype(&eglGetError)>("eglGetError");
  return next();
}

}  // extern "C"
