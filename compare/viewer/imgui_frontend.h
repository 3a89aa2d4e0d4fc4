// Dear ImGui on the viewer's GLFW window: context, GLFW and OpenGL 3 back ends (Debian's
// libimgui-dev 1.86; the GL back end loads its own few entry points, apart from glad's).
#pragma once

struct GLFWwindow;

namespace isotrace::viewer {

class ImGuiFrontend {
 public:
  // Needs the window's GL context current. Throws isotrace::Error when a back end fails.
  explicit ImGuiFrontend(GLFWwindow* window);
  ~ImGuiFrontend();
  ImGuiFrontend(const ImGuiFrontend&) = delete;
  ImGuiFrontend& operator=(const ImGuiFrontend&) = delete;

  void new_frame();
  // Draws the frame's UI over whatever the default framebuffer holds.
  void render();
  // This frame saw input (the mouse moved, a wheel turned, characters were typed): draw the
  // next frame too, though the events came while polling rather than waiting.
  bool in_use() const;
};

}  // namespace isotrace::viewer
