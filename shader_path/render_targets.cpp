#include "shader_path/render_targets.h"

#include <cstring>

#include "common/error.h"
#include "shader_path/gl_check.h"

namespace isotrace::glsl {

namespace {

// Integer textures must not be filtered; nothing samples these, but keep them complete.
GLuint make_texture(GLenum format, int width, int height) {
  return gl::create_texture_2d(format, width, height, GL_NEAREST);
}

// The one texture of a set other than full, and its format.
GLenum single_format(ChannelSet channels) {
  return channels == ChannelSet::display ? GL_R32UI : GL_R32F;
}

}  // namespace

RenderTargets::RenderTargets(int width, int height, ChannelSet channels)
    : width_(width), height_(height), channels_(channels) {
  if (width <= 0 || height <= 0) throw Error("render targets need a positive size", {}, "image");
  GLint max_size = 0;
  ISOTRACE_GL(glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size));
  if (width > max_size || height > max_size) {
    throw Error("image " + std::to_string(width) + "x" + std::to_string(height) +
                    " exceeds this GL's texture size limit " + std::to_string(max_size),
                {}, "image");
  }
  const bool full = channels == ChannelSet::full;
  colour_ = make_texture(full ? GL_RGBA32F : single_format(channels), width, height);
  ISOTRACE_GL(glCreateFramebuffers(1, &framebuffer_));
  ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0));
  if (full) {
    normal_t_ = make_texture(GL_RGBA32F, width, height);
    counts_ = make_texture(GL_RGBA32UI, width, height);
    ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT1, normal_t_, 0));
    ISOTRACE_GL(glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT2, counts_, 0));
  }
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  ISOTRACE_GL(glNamedFramebufferDrawBuffers(framebuffer_, full ? 3 : 1, buffers));
  const GLenum status =
      ISOTRACE_GL(glCheckNamedFramebufferStatus(framebuffer_, GL_DRAW_FRAMEBUFFER));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("the render targets of --channels " + std::string(name_of(channels)) +
                    " are not a complete framebuffer (status 0x" + std::to_string(status) + ")",
                {}, "gl");
  }
  const size_t pixels = size_t(width) * size_t(height);
  ISOTRACE_GL(glCreateBuffers(1, &pack_buffer_));
  const size_t bytes = pixels * size_t(bytes_per_pixel(channels));
  ISOTRACE_GL(glNamedBufferData(pack_buffer_, GLsizeiptr(bytes), nullptr, GL_STREAM_READ));
}

RenderTargets::~RenderTargets() {
  glDeleteBuffers(1, &pack_buffer_);
  glDeleteFramebuffers(1, &framebuffer_);
  const GLuint textures[] = {colour_, normal_t_, counts_};  // 0 is ignored
  glDeleteTextures(3, textures);
}

void RenderTargets::bind_for_draw() const {
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_));
  ISOTRACE_GL(glViewport(0, 0, width_, height_));
}

void RenderTargets::bind_as_images() const {
  if (channels_ != ChannelSet::full) {
    ISOTRACE_GL(
        glBindImageTexture(0, colour_, 0, GL_FALSE, 0, GL_WRITE_ONLY, single_format(channels_)));
    return;
  }
  ISOTRACE_GL(glBindImageTexture(0, colour_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F));
  ISOTRACE_GL(glBindImageTexture(1, normal_t_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F));
  ISOTRACE_GL(glBindImageTexture(2, counts_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32UI));
}

void RenderTargets::read_into(Frame& frame) {
  // The frames of a render loop are read into one Frame: reallocated only when it is not yet
  // of this size and set.
  const bool shaped = frame.width == width_ && frame.height == height_ &&
                      frame.has_colour() == (channels_ != ChannelSet::depth) &&
                      frame.has_depth() == (channels_ != ChannelSet::display) &&
                      frame.has_counts() == (channels_ == ChannelSet::full);
  if (!shaped) frame.resize(width_, height_, channels_);
  if (channels_ == ChannelSet::full)
    read_full(frame);
  else
    read_one(frame);
}

void RenderTargets::read_one(Frame& frame) {
  const size_t n = frame.pixel_count();
  const size_t bytes = n * sizeof(uint32_t);  // R32UI or R32F
  ISOTRACE_GL(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  ISOTRACE_GL(glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT));
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_buffer_));
  if (channels_ == ChannelSet::display)
    ISOTRACE_GL(glGetTextureImage(colour_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, GLsizei(bytes),
                                  reinterpret_cast<void*>(0)));
  else
    ISOTRACE_GL(glGetTextureImage(colour_, 0, GL_RED, GL_FLOAT, GLsizei(bytes),
                                  reinterpret_cast<void*>(0)));
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_PACK_BUFFER, 0));
  const auto* data = static_cast<const unsigned char*>(
      ISOTRACE_GL(glMapNamedBufferRange(pack_buffer_, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT)));
  if (!data) throw Error("glMapNamedBufferRange gave no pointer for the readback", {}, "gl");
  if (channels_ == ChannelSet::depth) {
    std::memcpy(frame.z.data(), data, bytes);
  } else {
    unpack_rgba8(data, n, frame.rgba.data());  // the Frame holds each byte as q / 255
  }
  ISOTRACE_GL(glUnmapNamedBuffer(pack_buffer_));
}

void RenderTargets::read_full(Frame& frame) {
  const size_t n = frame.pixel_count();
  const size_t colour_bytes = n * 4 * sizeof(float), normal_t_bytes = colour_bytes;
  const size_t counts_bytes = n * 4 * sizeof(uint32_t);
  ISOTRACE_GL(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  // Compute writes reach the texture reads only through this barrier; after a draw it is cheap.
  ISOTRACE_GL(glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT));
  // Into a pixel buffer first, then mapped: the driver copies into memory it owns (a DMA on a
  // GPU) instead of into pageable host memory, which measured several times slower for these
  // 40 bytes a pixel.
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_buffer_));
  ISOTRACE_GL(glGetTextureImage(colour_, 0, GL_RGBA, GL_FLOAT, GLsizei(colour_bytes),
                                reinterpret_cast<void*>(0)));
  ISOTRACE_GL(glGetTextureImage(normal_t_, 0, GL_RGBA, GL_FLOAT, GLsizei(normal_t_bytes),
                                reinterpret_cast<void*>(colour_bytes)));
  ISOTRACE_GL(glGetTextureImage(counts_, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, GLsizei(counts_bytes),
                                reinterpret_cast<void*>(colour_bytes + normal_t_bytes)));
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_PACK_BUFFER, 0));
  const auto* bytes = static_cast<const unsigned char*>(ISOTRACE_GL(glMapNamedBufferRange(
      pack_buffer_, 0, GLsizeiptr(colour_bytes + normal_t_bytes + counts_bytes), GL_MAP_READ_BIT)));
  if (!bytes) throw Error("glMapNamedBufferRange gave no pointer for the readback", {}, "gl");
  std::memcpy(frame.rgba.data(), bytes, colour_bytes);
  const auto* normal_t = reinterpret_cast<const float*>(bytes + colour_bytes);
  const auto* counts = reinterpret_cast<const uint32_t*>(bytes + colour_bytes + normal_t_bytes);
  for (size_t k = 0; k < n; ++k) {
    frame.nx[k] = normal_t[4 * k + 0];
    frame.ny[k] = normal_t[4 * k + 1];
    frame.nz[k] = normal_t[4 * k + 2];
    frame.z[k] = normal_t[4 * k + 3];
    frame.steps[k] = counts[4 * k + 0];
    frame.invalid[k] = counts[4 * k + 1];
    frame.uncertain[k] = counts[4 * k + 2];
    frame.splits[k] = counts[4 * k + 3];
  }
  ISOTRACE_GL(glUnmapNamedBuffer(pack_buffer_));
}

}  // namespace isotrace::glsl
