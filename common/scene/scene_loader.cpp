#include "common/scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <toml++/toml.h>

#include "common/scene/scene_limits.h"
#include "common/scene/scene_sections.h"
#include "common/scene/scene_text.h"
#include "common/scene/toml_table.h"

namespace isotrace {
namespace {

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> keys = {"name",  "camera", "image",   "params",
                                                "march", "light",  "shading", "surface"};
  return keys;
}

// A section's key written at the top level ("step = 0.3" above [march]) is the likeliest slip
// of all; name the section it belongs in rather than a far-fetched top-level suggestion.
void check_top_level_keys(const TomlTable& root) {
  for (const std::string& key : root.unknown_keys(top_level_keys())) {
    for (const SectionKeys& section : section_keys())
      if (std::find(section.keys.begin(), section.keys.end(), key) != section.keys.end())
        throw Error("unknown key '" + key + "' at the top level; it belongs in " + section.header,
                    root.key_where(key), key);
  }
  root.require_known_keys(top_level_keys());
}

toml::table parse_toml(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw Error("TOML syntax error: " + std::string(e.description()),
                location_of(e.source(), path));
  }
}

void read_surfaces(const TomlTable& root, std::string_view text, std::vector<Surface>& out) {
  // Surfaces are the one thing without a default, and an absent table has no line to point
  // at: the start of the file is where a reader looks first.
  if (!root.has("surface"))
    throw Error("the scene has no surface; add at least one [[surface]] table",
                SourceLocation{root.where().file, 1, 1}, "surface");
  const std::vector<TomlTable> tables = root.tables("surface", kMaxSurfaces, "surfaces");
  if (tables.empty()) root.fail("surface", "the scene has no surface; the array is empty");
  for (size_t i = 0; i < tables.size(); ++i) out.push_back(read_surface(tables[i], int(i), text));
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& path) {
  const toml::table document = parse_toml(checked_scene_text(text, path), path);
  const TomlTable root(document, "", path);
  check_top_level_keys(root);

  Scene scene;
  scene.path = path;
  scene.name = path.empty() ? "scene" : std::filesystem::path(path).stem().string();
  read_name(root, scene.name);
  if (auto t = root.table("camera")) read_camera(*t, scene.camera);
  if (auto t = root.table("image")) read_image(*t, scene.image);
  if (auto t = root.table("params")) read_params(*t, scene.params);
  if (auto t = root.table("march")) read_march(*t, scene.march);
  if (auto t = root.table("shading")) read_shading(*t, scene.shading);
  for (const TomlTable& t : root.tables("light", kMaxLights, "lights"))
    read_light(t, scene.lights.emplace_back());
  if (scene.lights.empty()) scene.lights.emplace_back();
  read_surfaces(root, text, scene.surfaces);
  return scene;
}

Scene load_scene(const std::string& path) {
  return parse_scene(read_scene_file(path), path);
}

Scene scene_from_expression(const std::string& f, double bounds_radius) {
  // Column 1 of an empty file: an expression error then points at its column in the argument.
  const SourceLocation at{"", 1, 1};
  if (f.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error("the expression is empty", at, "expr");
  if (!(bounds_radius > 0.0) || !std::isfinite(bounds_radius))
    throw Error("the bounds radius must be positive", {}, "bounds.radius");
  Scene scene;
  scene.name = "expr";
  scene.lights.emplace_back();
  Surface surface;
  surface.name = "expr";
  surface.where = at;
  surface.f = f;
  surface.f_where = at;
  surface.bounds.kind = Bounds::Kind::sphere;
  surface.bounds.radius = bounds_radius;
  scene.surfaces.push_back(surface);
  return scene;
}

}  // namespace isotrace
