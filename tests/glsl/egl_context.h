// This machine's EGL context for the llvmpipe tests that need one of their own (llvmpipe in CI):
// the context, current on this thread, or null with the reason in `why`, for the test to skip
// with.
#pragma once

#include <memory>
#include <string>

#include "common/error.h"
#include "shader_path/gl_context.h"

namespace isotrace::glsl_test {

inline std::unique_ptr<gl::Context> egl_context(std::string& why) {
  try {
    return gl::create_headless_context(gl::Backend::egl);
  } catch (const Error& e) {
    why = e.message();
    return nullptr;
  }
}

}  // namespace isotrace::glsl_test
