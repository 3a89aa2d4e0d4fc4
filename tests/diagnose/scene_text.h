// Small scenes for the warning tests: one implicit surface at the origin, 16x16 pixels.
#pragma once

#include <string>

#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace::testing_scenes {

// `extra` goes before the surface: [params], [march] tables.
inline std::string implicit_scene(
    const std::string& f, const std::string& extra = "",
    const std::string& bounds = "center = [0.0, 0.0, 0.0], radius = 1.5") {
  return "[image]\nwidth = 16\nheight = 16\n" + extra + "\n[[surface]]\nf = \"" + f +
         "\"\nbounds = { " + bounds + " }\n";
}

inline Plan implicit_plan(const std::string& f, const std::string& extra = "",
                          const std::string& bounds = "center = [0.0, 0.0, 0.0], radius = 1.5") {
  return make_plan(parse_scene(implicit_scene(f, extra, bounds), "s.toml"));
}

}  // namespace isotrace::testing_scenes
