#include "compare/viewer/presenter.h"

#include <algorithm>
#include <string>

#include "common/error.h"
#include "shader_path/gl_check.h"

namespace isotrace::viewer {
namespace {

// A full-screen triangle clipped by the viewport to the rectangle. Window rows run down and GL's
// run up, and texel row 0 is the picture's top, so v is flipped.
constexpr const char* kVertex = R"(#version 450 core
out vec2 uv;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  uv = vec2(p.x, 1.0 - p.y);  // (0, 1) at the viewport's bottom left, (1, 0) at its top right
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// IEC 61966-2-1, as common/image/png.cpp's linear_to_srgb, clamped to [0, 1].
constexpr const char* kFragment = R"(#version 450 core
in vec2 uv;
out vec4 colour;
layout(binding = 0) uniform sampler2D picture;
uniform bool encode_srgb;
vec3 srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}
void main() {
  vec3 c = texture(picture, uv).rgb;
  colour = vec4(encode_srgb ? srgb(c) : c, 1.0);
}
)";

GLuint compile(GLenum type, const char* text) {
  std::string log;
  const GLuint shader = gl::compile_shader(type, text, log);
  if (!shader) throw Error("viewer: the presenting shader does not compile: " + log, {}, "gl");
  return shader;
}

}  // namespace

Presenter::Presenter() {
  const GLuint vertex = compile(GL_VERTEX_SHADER, kVertex);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, kFragment);
  std::string log;
  program_ = gl::link_program({vertex, fragment}, log);
  if (!program_) throw Error("viewer: the presenting program does not link: " + log, {}, "gl");
  encode_location_ = ISOTRACE_GL(glGetUniformLocation(program_, "encode_srgb"));
  ISOTRACE_GL(glCreateVertexArrays(1, &vertex_array_));
}

Presenter::~Presenter() {
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteProgram(program_);
}

void Presenter::draw(GLuint texture, const Rect& rect, int framebuffer_height,
                     bool encode_srgb) const {
  if (!texture || rect.w <= 0 || rect.h <= 0) return;
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0));
  ISOTRACE_GL(glViewport(rect.x, framebuffer_height - rect.y - rect.h, rect.w, rect.h));
  ISOTRACE_GL(glDisable(GL_BLEND));
  ISOTRACE_GL(glDisable(GL_DEPTH_TEST));
  ISOTRACE_GL(glDisable(GL_SCISSOR_TEST));
  ISOTRACE_GL(glUseProgram(program_));
  ISOTRACE_GL(glProgramUniform1i(program_, encode_location_, encode_srgb ? 1 : 0));
  ISOTRACE_GL(glBindTextureUnit(0, texture));
  ISOTRACE_GL(glBindVertexArray(vertex_array_));
  ISOTRACE_GL(glDrawArrays(GL_TRIANGLES, 0, 3));
  ISOTRACE_GL(glBindVertexArray(0));
  ISOTRACE_GL(glUseProgram(0));
}

PictureTexture::~PictureTexture() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void PictureTexture::upload(const Rgb8Image& picture) {
  if (picture.width <= 0 || picture.height <= 0) return;
  if (!texture_ || width_ != picture.width || height_ != picture.height) {
    if (texture_) glDeleteTextures(1, &texture_);
    // Linear: a heatmap is shown scaled to the view, and its legend's text reads better so.
    texture_ = gl::create_texture_2d(GL_RGB8, picture.width, picture.height, GL_LINEAR);
    width_ = picture.width;
    height_ = picture.height;
  }
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0));
  ISOTRACE_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));  // rows of 3 bytes a pixel, unpadded
  ISOTRACE_GL(glTextureSubImage2D(texture_, 0, 0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE,
                                  picture.pixels.data()));
  ISOTRACE_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 4));
}

Rgb8Image read_back_buffer(int width, int height) {
  Rgb8Image bottom_up(width, height);
  ISOTRACE_GL(glBindFramebuffer(GL_READ_FRAMEBUFFER, 0));
  ISOTRACE_GL(glReadBuffer(GL_BACK));
  ISOTRACE_GL(glBindBuffer(GL_PIXEL_PACK_BUFFER, 0));
  ISOTRACE_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  ISOTRACE_GL(glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.pixels.data()));
  ISOTRACE_GL(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  // GL's row 0 is the bottom; images here are stored top row first.
  Rgb8Image out(width, height);
  const size_t row = size_t(width) * 3;
  for (int j = 0; j < height; ++j)
    std::copy_n(bottom_up.pixels.begin() + std::ptrdiff_t(size_t(height - 1 - j) * row), row,
                out.pixels.begin() + std::ptrdiff_t(size_t(j) * row));
  return out;
}

}  // namespace isotrace::viewer
