// Draws pictures into rectangles of the window's default framebuffer: the paths' textures
// (linear float colour, encoded to sRGB here with the same transfer function as the PNG
// previews, so a screenshot shows what `isotrace render -o x.png` writes) and 8-bit pictures
// that are display-ready already (heatmaps).
#pragma once

#include <glad/gl.h>

#include "common/image/rgb8_image.h"
#include "compare/viewer/view_layout.h"

namespace isotrace::viewer {

class Presenter {
 public:
  Presenter();  // needs the window's context current; compiles a small program
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Fills `rect` (window pixels, top left origin) of a framebuffer `framebuffer_height` pixels
  // high with `texture`, whose texel row 0 is the picture's top. `encode_srgb`: the texture
  // holds linear colour.
  void draw(GLuint texture, const Rect& rect, int framebuffer_height, bool encode_srgb) const;

 private:
  GLuint program_ = 0, vertex_array_ = 0;
  GLint encode_location_ = -1;
};

// An RGB8 texture for display-ready pictures, reallocated only when the size changes.
class PictureTexture {
 public:
  PictureTexture() = default;
  ~PictureTexture();
  PictureTexture(const PictureTexture&) = delete;
  PictureTexture& operator=(const PictureTexture&) = delete;

  void upload(const Rgb8Image& picture);
  GLuint id() const { return texture_; }

 private:
  GLuint texture_ = 0;
  int width_ = 0, height_ = 0;
};

// The window's back buffer as drawn so far this frame, top row first. Called before the swap,
// so the picture is the one about to be shown.
Rgb8Image read_back_buffer(int width, int height);

}  // namespace isotrace::viewer
