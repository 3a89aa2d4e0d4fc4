// The uniform block's layout on llvmpipe (uniform_block_check.h; the NVIDIA driver's in
// render_nvidia_test.cpp).
#include "shader_path/gl_context.h"
#include "uniform_block_check.h"

namespace isotrace::glsl {
namespace {

TEST(UniformBlock, TheDriversStd140OffsetsAreTheHostsForEveryMember) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_headless_context(gl::Backend::egl);
  } catch (const Error& e) {
    GTEST_SKIP() << "no GL 4.5 context through EGL here: " << e.message();
  }
  glsl_test::expect_driver_std140_offsets_are_the_hosts(context->renderer());
}

TEST(UniformBlock, InDoubleTheDriversStd140OffsetsAreTheHostsForEveryMember) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_headless_context(gl::Backend::egl);
  } catch (const Error& e) {
    GTEST_SKIP() << "no GL 4.5 context through EGL here: " << e.message();
  }
  glsl_test::expect_driver_std140_offsets_are_the_hosts(context->renderer(),
                                                        codegen::Precision::f64);
}

}  // namespace
}  // namespace isotrace::glsl
