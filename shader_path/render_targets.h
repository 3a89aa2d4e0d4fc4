// The render targets of both GLSL variants, one texture per group of Frame channels. The full
// channel set (common/image/channel_set.h) has three:
//   colour    RGBA32F  linear shaded colour
//   normal_t  RGBA32F  unit normal (xyz) and t of the hit (w; +inf where none)
//   counts    RGBA32UI evaluations of f, invalid roots, uncertain leaves, splits (integers)
// the display set one R32UI (RGBA8 packed by the shader, R in the low byte: the rounding is
// the program's own, not GL's unorm conversion, whose ties are the implementation's), the
// depth set one R32F (t, +inf where none).
// The fragment variant draws into them through a framebuffer object, the compute variant
// writes them as images; either way they are read back the same way. Texel row r holds image
// row r from the top (the shaders map rows so), so the readback needs no flip.
#pragma once

#include <glad/gl.h>

#include <cstdint>

#include "common/image/channel_set.h"
#include "common/image/frame.h"

namespace isotrace::glsl {

class RenderTargets {
 public:
  // Needs a current GL context. Throws isotrace::Error when the framebuffer is incomplete.
  RenderTargets(int width, int height, ChannelSet channels = ChannelSet::full);
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  ChannelSet channels() const { return channels_; }
  // What a window presents: the RGBA32F colour of the full set; 0 for another set.
  GLuint colour_texture() const { return channels_ == ChannelSet::full ? colour_ : 0; }

  void bind_for_draw() const;   // framebuffer, draw buffers, viewport
  void bind_as_images() const;  // image units 0, 1, 2 (main_compute.glsl's bindings)
  // Copies the set's channels into `frame` (resized to the targets' size, the others absent).
  // Waits for the GPU.
  void read_into(Frame& frame);

 private:
  void read_full(Frame& frame);
  void read_one(Frame& frame);  // the display or depth set's one texture

  int width_, height_;
  ChannelSet channels_;
  // colour_ is the first target of every set: RGBA32F (full), R32UI (display), R32F (depth).
  GLuint colour_ = 0, normal_t_ = 0, counts_ = 0, framebuffer_ = 0;
  GLuint pack_buffer_ = 0;  // the readback's pixel buffer: every target, one after another
};

}  // namespace isotrace::glsl
