// The GLFW window context the viewer will draw into: a GL 4.5 core context where a display
// exists (a desktop, or Xvfb: `xvfb-run -a ctest -R GlslWindow`). Skips, saying so, without one.
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/error.h"
#include "shader_path/window_context.h"

namespace isotrace {
namespace {

TEST(GlslWindow, AHiddenWindowGivesAGl45CoreContextWhereThereIsADisplay) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) GTEST_SKIP() << "no display (DISPLAY unset): run under xvfb-run";
  try {
    gl::WindowContext window(64, 64, "isotrace test", false);
    window.make_current();
    EXPECT_EQ(window.backend(), "glfw");
    EXPECT_FALSE(window.renderer().empty());
    EXPECT_NE(window.version().find("4.5"), std::string::npos) << window.version();
    EXPECT_FALSE(window.should_close());
    window.swap_buffers();
  } catch (const Error& e) {
    FAIL() << "display " << display << " is set but: " << e.message();
  }
}

}  // namespace
}  // namespace isotrace
