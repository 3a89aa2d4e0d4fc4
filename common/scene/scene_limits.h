// The bounds a scene file is held to. The loader checks each one as early as it can be known:
// the size before a byte is parsed, the counts of params, lights and surfaces before any of
// them is read, so a hostile file fails in milliseconds instead of after gigabytes.
#pragma once

#include <cstddef>

namespace isotrace {

// Largest scene file. Scenes are a few kilobytes of TOML; 1 MiB leaves room for a long
// generated expression (common/expr/limits.h caps one at the same size).
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(1) << 20;

// Limits of the fixed-size device-side scene description (common/march/scene_data.h repeats
// the first two, checked by a static_assert in common/device_scene.cpp): every path marches at
// most this many surfaces and lights and passes at most this many parameters.
inline constexpr int kMaxSurfaces = 16;
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxParams = 32;
// Longest parameter name. A name becomes an identifier in the generated GLSL ("u_<name>"),
// where glslang refuses identifiers past 1024 characters, and in every report; 64 is plenty.
inline constexpr std::size_t kMaxParamNameLength = 64;

}  // namespace isotrace
