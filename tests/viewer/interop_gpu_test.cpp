// The viewer's CUDA-GL interop route on an NVIDIA GPU, without a display: NVIDIA's GL through
// headless EGL stands in for the window's context (interop needs only a current GL context on
// the CUDA device). The frame that arrives through the mapped GL buffer, and the texture GL
// copies from it on the GPU, must be exactly the frame CudaPath::render reads back itself: same
// kernel, same device. Skips, saying why, where there is no CUDA or no NVIDIA GL.
#include <gtest/gtest.h>

#include <memory>

#include "common/scene/scene_loader.h"
#include "compare/harness/frame_diff.h"
#include "compare/paths/path_table.h"
#include "compare/viewer/cuda_interop_source.h"
#include "compare/viewer/view_source.h"
#include "shader_path/gl_check.h"
#include "shader_path/gl_context.h"
#include "tests/support/scene_files.h"

#ifdef ISOTRACE_HAVE_CUDA
#include "cuda_path/cuda_path.h"
#endif

namespace isotrace::viewer {
namespace {

#ifdef ISOTRACE_HAVE_CUDA

// NVIDIA's GL current on this thread, or the reason there is none.
std::unique_ptr<gl::Context> nvidia_gl(std::string& why) {
  if (auto no_cuda = unavailable_reason("cuda", PathOptions{})) {
    why = "no CUDA here: " + *no_cuda;
    return nullptr;
  }
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_egl_context();
  } catch (const Error& e) {
    why = "no EGL GL 4.5 context: " + e.message();
    return nullptr;
  }
  context->make_current();
  if (!context->is_nvidia()) {
    why = "EGL gives " + context->renderer() + ", not NVIDIA's GL: no interop to test";
    return nullptr;
  }
  return context;
}

Plan poster_plan(const std::string& name) {
  // Through source_root(): on the GPU host the bundle's scenes are found by $ISOTRACE_SOURCE_DIR.
  Scene scene = load_scene(
      (test_support::source_root() / "scenes/poster" / (std::string(name) + ".toml")).string());
  scene.image = {320, 180};
  return make_plan(scene);
}

TEST(ViewerCudaInterop, TheMappedBufferAndItsTextureHoldExactlyTheCudaPathsFrame) {
  std::string why;
  const std::unique_ptr<gl::Context> gl = nvidia_gl(why);
  if (!gl) GTEST_SKIP() << why;
  std::unique_ptr<ViewSource> interop = make_cuda_interop_source(*gl, PathOptions{});
  cuda::CudaPath direct;
  for (const char* name : {"three-spheres", "torus", "blobby"}) {
    const Plan plan = poster_plan(name);
    interop->render(plan);
    const Frame via_gl = interop->read_frame();
    const Frame host = direct.render(plan, RenderRequest{}).frame;
    const FrameDiff d = diff_frames(via_gl, host);
    EXPECT_TRUE(d.colour_identical()) << name << ": RMSE " << d.rgb_rmse;
    EXPECT_EQ(d.hit_mismatches, 0u) << name;
    EXPECT_EQ(via_gl.z, host.z) << name;
    EXPECT_EQ(via_gl.steps, host.steps) << name;
    EXPECT_EQ(via_gl.invalid, host.invalid) << name;
    // The texture the window draws was filled from the buffer on the GPU.
    std::vector<float> texels(host.rgba.size());
    ISOTRACE_GL(glGetTextureImage(interop->texture(), 0, GL_RGBA, GL_FLOAT,
                                  GLsizei(texels.size() * sizeof(float)), texels.data()));
    EXPECT_EQ(texels, host.rgba) << name;
    const std::vector<double> times = interop->take_times();
    ASSERT_EQ(times.size(), 1u) << name;
    EXPECT_GT(times[0], 0.0) << name;
  }
}

TEST(ViewerCudaInterop, TheRightSideChoosesInteropWhereGlIsOnTheCudaDevice) {
  std::string why;
  const std::unique_ptr<gl::Context> gl = nvidia_gl(why);
  if (!gl) GTEST_SKIP() << why;
  const RightSource right = make_right_source("auto", *gl, PathOptions{});
  EXPECT_EQ(right.source->name(), "cuda");
  EXPECT_EQ(right.source->route_tag(), "CUDA-GL interop") << right.source->route();
  EXPECT_TRUE(right.note.empty()) << right.note;
}

#else

TEST(ViewerCudaInterop, TheMappedBufferAndItsTextureHoldExactlyTheCudaPathsFrame) {
  GTEST_SKIP() << "this build has no CUDA path";
}

#endif

}  // namespace
}  // namespace isotrace::viewer
