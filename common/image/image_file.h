// One call for "write this frame where the user asked": the extension picks the format.
#pragma once

#include <string>

#include "common/image/frame.h"

namespace isotrace {

// ".exr" (every channel and the metadata) or ".png" (sRGB preview), case-insensitive.
// Any other name is an isotrace::Error naming the file and both accepted extensions.
void write_image(const Frame& frame, const std::string& path);

}  // namespace isotrace
