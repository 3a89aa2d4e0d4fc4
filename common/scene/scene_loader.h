// Loads and validates a scene file (TOML). Every problem is an isotrace::Error naming
// file:line:column and the key, with "did you mean" for a misspelt key.
#pragma once

#include <string>
#include <string_view>

#include "common/scene/scene.h"

namespace isotrace {

Scene load_scene(const std::string& path);

// Parses TOML text as if it came from `path` (used by tests and by --expr scenes).
Scene parse_scene(std::string_view text, const std::string& path);

// A scene made from one expression, for `isotrace check --expr`: default camera and march,
// bounds a sphere of the given radius at the origin.
Scene scene_from_expression(const std::string& f, double bounds_radius = 2.0);

}  // namespace isotrace
