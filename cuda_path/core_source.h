// The marching-core headers (common/march/*.h) as text, embedded at build time by
// cuda_path/embed_core_source.cmake. NVRTC receives them as in-memory headers under the very
// names the sources include ("common/march/march_core.h"), so the CUDA kernel compiles the same
// bytes that the host compiler compiles for the cpu path, and the two cannot drift apart.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace isotrace::cuda {

struct EmbeddedFile {
  const char* name;  // path from the repository root, e.g. "common/march/march_core.h"
  const char* text;  // exact bytes of the file, NUL-terminated
  std::size_t size;  // bytes, without the terminating NUL

  std::string_view view() const { return {text, size}; }
};

// Every header under common/march/, sorted by name.
std::span<const EmbeddedFile> core_source_files();

}  // namespace isotrace::cuda
