// A Frame's buffers must agree with its size before anything is written from it: a short
// buffer would otherwise be read past its end by the image libraries.
#pragma once

#include <string>

#include "common/image/frame.h"

namespace isotrace {

// Throws isotrace::Error naming `file` when the size is not positive or a buffer has the wrong
// length. rgba must hold 4 floats a pixel; each auxiliary channel (z, normals, steps, invalid)
// holds one value a pixel or is empty, meaning "this path does not produce it".
void check_frame_buffers(const Frame& frame, const std::string& file);

}  // namespace isotrace
