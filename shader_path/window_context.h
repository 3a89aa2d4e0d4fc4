// A GLFW window with a GL 4.5 core context, for the viewer. Minimal for now: it opens, makes
// its context current, swaps and reports close requests. GLFW needs a display (a desktop, or
// Xvfb in tests); without one, opening throws isotrace::Error saying so.
#pragma once

#include <memory>
#include <string>

#include "shader_path/gl_context.h"

struct GLFWwindow;

namespace isotrace::gl {

class WindowContext final : public Context {
 public:
  // `visible` false gives a hidden window: an off-screen context where a display exists.
  WindowContext(int width, int height, const std::string& title, bool visible);
  ~WindowContext() override;

  GLFWwindow* window() const { return window_; }
  void swap_buffers();
  bool should_close() const;
  // Waits for input at most `seconds` (the viewer redraws only when something changed).
  static void wait_events(double seconds);

 protected:
  void bind() override;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace isotrace::gl
