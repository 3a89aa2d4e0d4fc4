#include "shader_path/render_targets.h"

#include "common/error.h"
#include "shader_path/gl_check.h"

namespace isotrace::glsl {

namespace {

GLuint make_texture(GLenum format, int width, int height) {
  GLuint texture = 0;
  ISOTRACE_GL(glCreateTextures(GL_TEXTURE_2D, 1, &texture));
  ISOTRACE_GL(glTextureStorage2D(texture, 1, format, width, height));
  // Integer textures must not be filtered; nothing samples these, but keep them complete.
  ISOTRACE_GL(glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
  ISOTRACE_GL(glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
  return texture;
}

}  // namespace

RenderTargets::RenderTargets(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw Error("render targets need a positive size", {}, "image");
  GLint max_size = 0;
  ISOTRACE_GL(glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size));
  if (width > max_size || height > max_size) {
    throw Error("image " + std::to_string(width) + "x" + std::to_string(height) +
                    " exceeds this GL's texture size limit " + std::to_string(max_size),
                {}, "image");
  }
  colour_ = make_texture(GL_RGBA32F, width, height);
  normal_t_ = make_texture(GL_RGBA32F, width, height);
  counts_ = make_texture(GL_RG32UI, width, height);
  ISOTRACE_GL(glCreateFramebuffers(1, &framebuffer_));
  ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0));
  ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT1, normal_t_, 0));
  ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT2, counts_, 0));
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  ISOTRACE_GL(glNamedFramebufferDrawBuffers(framebuffer_, 3, buffers));
  const GLenum status =
      ISOTRACE_GL(glCheckNamedFramebufferStatus(framebuffer_, GL_DRAW_FRAMEBUFFER));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("the float render targets are not a complete framebuffer (status 0x" +
                    std::to_string(status) + ")",
                {}, "gl");
  }
  normal_t_host_.resize(size_t(width) * size_t(height) * 4);
  counts_host_.resize(size_t(width) * size_t(height) * 2);
}

RenderTargets::~RenderTargets() {
  glDeleteFramebuffers(1, &framebuffer_);
  const GLuint textures[] = {colour_, normal_t_, counts_};
  glDeleteTextures(3, textures);
}

void RenderTargets::bind_for_draw() const {
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_));
  ISOTRACE_GL(glViewport(0, 0, width_, height_));
}

void RenderTargets::bind_as_images() const {
  ISOTRACE_GL(glBindImageTexture(0, colour_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F));
  ISOTRACE_GL(glBindImageTexture(1, normal_t_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F));
  ISOTRACE_GL(glBindImageTexture(2, counts_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32UI));
}

void RenderTargets::read_into(Frame& frame) {
  if (frame.width != width_ || frame.height != height_) frame.resize(width_, height_);
  const size_t n = frame.pixel_count();
  ISOTRACE_GL(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  // Compute writes reach glGetTextureImage only through this barrier; after a draw it is cheap.
  ISOTRACE_GL(glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT));
  ISOTRACE_GL(glGetTextureImage(colour_, 0, GL_RGBA, GL_FLOAT, GLsizei(n * 4 * sizeof(float)),
                                frame.rgba.data()));
  ISOTRACE_GL(glGetTextureImage(normal_t_, 0, GL_RGBA, GL_FLOAT,
                                GLsizei(normal_t_host_.size() * sizeof(float)),
                                normal_t_host_.data()));
  ISOTRACE_GL(glGetTextureImage(counts_, 0, GL_RG_INTEGER, GL_UNSIGNED_INT,
                                GLsizei(counts_host_.size() * sizeof(uint32_t)),
                                counts_host_.data()));
  for (size_t k = 0; k < n; ++k) {
    frame.nx[k] = normal_t_host_[4 * k + 0];
    frame.ny[k] = normal_t_host_[4 * k + 1];
    frame.nz[k] = normal_t_host_[4 * k + 2];
    frame.z[k] = normal_t_host_[4 * k + 3];
    frame.steps[k] = counts_host_[2 * k + 0];
    frame.invalid[k] = counts_host_[2 * k + 1];
  }
}

}  // namespace isotrace::glsl
