#include "compare/viewer/cuda_interop_source.h"

#ifdef ISOTRACE_HAVE_CUDA

#include <utility>

#include "common/error.h"
#include "common/path_ids.h"
#include "compare/paths/cuda_options.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/gl_interop.h"
#include "cuda_path/packed_frame.h"
#include "shader_path/gl_check.h"

namespace isotrace::viewer {
namespace {

// The run's cuda options (compare/paths/cuda_options.h), less three the window decides: the
// device is 0, the one the window's GL runs on (interop maps a GL buffer of that context; the
// viewer has no --device), the march float and the channels full, whose colour the window shows.
cuda::CudaOptions cuda_options(const PathOptions& options) {
  cuda::CudaOptions o = cuda_options_of(options);
  o.device = 0;
  o.precision = codegen::Precision::f32;
  o.channels = ChannelSet::full;
  return o;
}

class CudaInteropSource final : public ViewSource {
 public:
  CudaInteropSource(const gl::Context& window, const PathOptions& options)
      : path_(cuda_options(options)) {
    // cuGLGetDevices would refuse Mesa's GL too, but naming the renderer says it plainly.
    if (!window.is_nvidia())
      throw Error("the window's GL is " + window.renderer() + ", not NVIDIA's", {}, "interop");
    if (auto why = cuda::gl_interop_unavailable_reason(path_.context()))
      throw Error(*why, {}, "interop");
  }
  ~CudaInteropSource() override {
    resource_.reset();  // unregistered before GL deletes the buffer
    if (buffer_) glDeleteBuffers(1, &buffer_);
    if (texture_) glDeleteTextures(1, &texture_);
  }

  std::string name() const override { return path_.name(); }
  std::string device() const override { return path_.device(); }
  std::string route() const override {
    return "CUDA-GL interop: mapped GL buffer, no CPU round trip";
  }
  std::string route_tag() const override { return "CUDA-GL interop"; }
  std::string clock() const override { return std::string(name_of(path_info(PathId::cuda).clock)); }

  void prepare(const Plan& plan) override { render(plan); }

  void render(const Plan& plan) override {
    resize(plan.image.width, plan.image.height);
    const size_t pixels = size_t(width_) * size_t(height_);
    {
      cuda::MappedGlBuffer mapped(*resource_);
      if (mapped.bytes() < pixels * cuda::kPackedBytesPerPixel)
        throw Error("cuda: the mapped GL buffer is smaller than a frame", {}, "interop");
      times_.push_back(
          path_.render_to_device(plan, cuda::packed_device_frame(mapped.pointer(), pixels)));
    }  // unmapped: GL may read the buffer now
    // The colour channel leads the packed buffer: an RGBA32F image GL copies on the GPU.
    ISOTRACE_GL(glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer_));
    ISOTRACE_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 4));
    ISOTRACE_GL(
        glTextureSubImage2D(texture_, 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, nullptr));
    ISOTRACE_GL(glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0));
  }

  std::vector<double> take_times() override { return std::exchange(times_, {}); }
  GLuint texture() const override { return texture_; }

  Frame read_frame() override {
    Frame frame;
    if (!buffer_) return frame;
    std::vector<unsigned char> bytes(size_t(width_) * size_t(height_) * cuda::kPackedBytesPerPixel);
    ISOTRACE_GL(glGetNamedBufferSubData(buffer_, 0, GLsizeiptr(bytes.size()), bytes.data()));
    cuda::unpack_frame(bytes.data(), width_, height_, frame);
    return frame;
  }

 private:
  // A new size needs a new buffer, a new registration and a new texture.
  void resize(int width, int height) {
    if (resource_ && width == width_ && height == height_) return;
    resource_.reset();
    if (buffer_) glDeleteBuffers(1, &buffer_);
    if (texture_) glDeleteTextures(1, &texture_);
    buffer_ = texture_ = 0;
    const size_t bytes = size_t(width) * size_t(height) * cuda::kPackedBytesPerPixel;
    ISOTRACE_GL(glCreateBuffers(1, &buffer_));
    // DYNAMIC_COPY: written by the device (CUDA), read by the device (the texture upload).
    ISOTRACE_GL(glNamedBufferData(buffer_, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY));
    texture_ = gl::create_texture_2d(GL_RGBA32F, width, height, GL_NEAREST);
    resource_ = std::make_unique<cuda::GlBufferResource>(path_.context(), buffer_);
    width_ = width;
    height_ = height;
  }

  cuda::CudaPath path_;
  std::unique_ptr<cuda::GlBufferResource> resource_;
  GLuint buffer_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
  std::vector<double> times_;
};

}  // namespace

std::unique_ptr<ViewSource> make_cuda_interop_source(const gl::Context& window,
                                                     const PathOptions& options) {
  return std::make_unique<CudaInteropSource>(window, options);
}

}  // namespace isotrace::viewer

#endif
