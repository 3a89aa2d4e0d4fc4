// The frame an implicit surface is evaluated in (docs/design.md "Local frames"): its own, with
// the origin at the centre of its bounds (the default), or the scene's, as written. `global`
// keeps the behaviour before local frames measurable (`--frame global`, `march.frame`).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isotrace {

enum class SurfaceFrame { local, global };

inline const std::vector<std::string>& surface_frame_names() {
  static const std::vector<std::string> names = {"local", "global"};
  return names;
}

inline std::string_view name_of(SurfaceFrame frame) {
  return surface_frame_names().at(frame == SurfaceFrame::local ? 0 : 1);
}

inline std::optional<SurfaceFrame> parse_surface_frame(std::string_view name) {
  if (name == "local") return SurfaceFrame::local;
  if (name == "global") return SurfaceFrame::global;
  return std::nullopt;
}

}  // namespace isotrace
