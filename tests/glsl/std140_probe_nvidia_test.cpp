// What the NVIDIA driver's shaders read from std140 blocks of doubles, against what it reports
// (std140_probe.h; the GPU host's log keeps every member read or reported elsewhere).
#include "shader_path/gl_context.h"
#include "std140_probe_test_cases.h"

namespace isotrace::glsl {
namespace {

TEST(Std140ProbeOnNvidia, TheDriverReadsAndReportsEveryMemberWhereStd140PutsIt) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_egl_context();
  } catch (const Error& e) {
    GTEST_SKIP() << "no NVIDIA GL (needs the GPU host): " << e.message();
  }
  if (!context->is_nvidia())
    GTEST_SKIP() << "no NVIDIA GL (needs the GPU host): EGL renders with " << context->renderer();
  glsl_test::expect_every_probe_std140(context->renderer());
}

}  // namespace
}  // namespace isotrace::glsl
