// Mesa's llvmpipe reads and reports every probed std140 block as the host packs it (CI).
#include "shader_path/gl_context.h"
#include "std140_probe_test_cases.h"

namespace isotrace::glsl {
namespace {

TEST(Std140Probe, LlvmpipeReadsAndReportsEveryMemberWhereStd140PutsIt) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_headless_context(gl::Backend::egl);
  } catch (const Error& e) {
    GTEST_SKIP() << "no GL 4.5 context through EGL here: " << e.message();
  }
  glsl_test::expect_every_probe_std140(context->renderer());
}

}  // namespace
}  // namespace isotrace::glsl
