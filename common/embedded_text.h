// A file's exact bytes compiled into the binary by common/embed_text_files.cmake: the marching
// core for NVRTC (cuda_path) and the GLSL marcher templates (shader_path). Both name and text
// are NUL-terminated, so they can be handed to C APIs as they are.
#pragma once

#include <cstddef>
#include <string_view>

namespace isotrace {

struct EmbeddedText {
  const char* name;  // the file's name relative to the folder it was embedded from
  const char* text;  // its exact bytes, NUL-terminated
  std::size_t size;  // bytes, without the terminating NUL

  std::string_view view() const { return {text, size}; }
};

}  // namespace isotrace
