// PNG previews (libpng). Frames are linear light; a preview is encoded with the sRGB transfer
// function, clamped to [0, 1], written opaque as 8-bit RGB with an sRGB chunk. It is for eyes
// only: every measurement reads the EXR.
#pragma once

#include <cstdint>
#include <string>

#include "common/image/frame.h"
#include "common/image/rgb8_image.h"

namespace isotrace {

// Linear [0, 1] -> sRGB-encoded [0, 1] (IEC 61966-2-1). Values outside are clamped; NaN -> 0.
double linear_to_srgb(double linear);
// The 8-bit code of a linear value: round(255 * linear_to_srgb(v)).
uint8_t linear_to_srgb8(double linear);

// Converts the frame's colour to an sRGB preview (alpha ignored: previews are opaque).
Rgb8Image srgb_preview(const Frame& frame);

// Written atomically (common/image/atomic_file.h). Throw isotrace::Error naming `path`.
void write_png(const Frame& frame, const std::string& path);
void write_png_rgb8(const Rgb8Image& image, const std::string& path);

// Reads any PNG as 8-bit RGB (libpng converts grey, palette and 16-bit; alpha is dropped
// against black). For tests and tools that check what was written.
Rgb8Image read_png_rgb8(const std::string& path);

}  // namespace isotrace
