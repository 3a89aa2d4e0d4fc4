// The marching-core headers (common/march/*.h) as text, embedded at build time by
// common/embed_text_files.cmake. NVRTC receives them as in-memory headers under the very
// names the sources include ("common/march/march_core.h"), so the CUDA kernel compiles the same
// bytes that the host compiler compiles for the cpu path, and the two cannot drift apart.
#pragma once

#include <span>

#include "common/embedded_text.h"

namespace isotrace::cuda {

// Named by its path from the repository root, e.g. "common/march/march_core.h".
using EmbeddedFile = EmbeddedText;

// Every header under common/march/, sorted by name.
std::span<const EmbeddedFile> core_source_files();

}  // namespace isotrace::cuda
