// The uniform block's layout on llvmpipe (uniform_block_check.h, std140_probe.h; the NVIDIA
// driver's in render_nvidia_test.cpp).
#include "egl_context.h"
#include "std140_probe_test_cases.h"
#include "uniform_block_check.h"

namespace isotrace::glsl {
namespace {

using glsl_test::egl_context;

TEST(UniformBlock, TheDriversStd140OffsetsAreTheHostsForEveryMember) {
  std::string why;
  const std::unique_ptr<gl::Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  glsl_test::expect_driver_std140_offsets_are_the_hosts(context->renderer());
}

TEST(UniformBlock, InDoubleTheDriversStd140OffsetsAreTheHostsForEveryMember) {
  std::string why;
  const std::unique_ptr<gl::Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  glsl_test::expect_driver_std140_offsets_are_the_hosts(context->renderer(),
                                                        codegen::Precision::f64);
}

// Mesa's llvmpipe reads and reports every probed std140 block as the host packs it.
TEST(Std140Probe, LlvmpipeReadsAndReportsEveryMemberWhereStd140PutsIt) {
  std::string why;
  const std::unique_ptr<gl::Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  glsl_test::expect_every_probe_std140(context->renderer());
}

// Placed at llvmpipe's reported offsets (its std140 ones), every member is read there too: the
// probe's other placement, whose question the NVIDIA driver is asked on the GPU host.
TEST(Std140Probe, LlvmpipeReadsEveryMemberWhereItReportsIt) {
  std::string why;
  const std::unique_ptr<gl::Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  glsl_test::expect_every_probe_read_where_reported(context->renderer());
}

}  // namespace
}  // namespace isotrace::glsl
