#include "common/image/png.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "common/error.h"
#include "common/image/atomic_file.h"
#include "common/image/frame_check.h"
#include "common/image/image_limits.h"

namespace isotrace {

// libpng's simplified API (png_image_*) is used rather than png_create_write_struct: it
// reports errors through a return value and a message instead of longjmp, which would skip
// C++ destructors.

double linear_to_srgb(double v) {
  if (!(v > 0.0)) return 0.0;  // also catches NaN
  if (v >= 1.0) return 1.0;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

uint8_t linear_to_srgb8(double v) {
  return uint8_t(std::lround(255.0 * linear_to_srgb(v)));
}

Rgb8Image srgb_preview(const Frame& frame) {
  if (!frame.has_colour())
    throw Error("a PNG preview needs colour, which --channels depth does not write (write .exr)",
                {}, "--channels");
  Rgb8Image image(frame.width, frame.height);
  const size_t n = frame.pixel_count();
  for (size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) image.pixels[3 * k + c] = linear_to_srgb8(frame.rgba[4 * k + c]);
  }
  return image;
}

void write_png_rgb8(const Rgb8Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * size_t(image.height) * 3) {
    throw Error("image to write is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " with " + std::to_string(image.pixels.size()) +
                    " bytes; expected 3 bytes a pixel",
                {path});
  }
  write_atomically(path, [&](const std::string& temp) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    // 8-bit non-linear RGB: libpng writes it with an sRGB chunk.
    png.format = PNG_FORMAT_RGB;
    errno = 0;
    const int ok = png_image_write_to_file(&png, temp.c_str(), 0, image.pixels.data(),
                                           png_int_32(3 * image.width), nullptr);
    // libpng's own message is "Write Error" for a full disk; the system's reason, left in
    // errno by the stdio call that failed, says which.
    std::string message = png.message;
    if (!ok && errno != 0) message += std::string(" (") + std::strerror(errno) + ")";
    png_image_free(&png);
    if (!ok) throw Error("cannot write PNG: " + message, {path});
  });
}

void write_png(const Frame& frame, const std::string& path) {
  check_frame_buffers(frame, path);
  write_png_rgb8(srgb_preview(frame), path);
}

Rgb8Image read_png_rgb8(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw Error("cannot read PNG: " + message, {path});
  }
  png.format = PNG_FORMAT_RGB;
  // The header's size is checked before the pixels are allocated: a corrupt or hostile file
  // may claim a million pixels a side.
  const std::string problem = image_size_problem(png.width, png.height);
  if (!problem.empty()) {
    png_image_free(&png);
    throw Error("PNG header: " + problem, {path});
  }
  Rgb8Image image(int(png.width), int(png.height));
  const png_color black{0, 0, 0};
  const int ok =
      png_image_finish_read(&png, &black, image.pixels.data(), png_int_32(3 * png.width), nullptr);
  const std::string message = png.message;
  png_image_free(&png);
  if (!ok) throw Error("cannot read PNG: " + message, {path});
  return image;
}

}  // namespace isotrace
