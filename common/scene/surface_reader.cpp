// [[surface]] tables: implicit surfaces with their bounds, analytic spheres and planes.
#include <algorithm>
#include <cmath>

#include "common/scene/key_suggestion.h"
#include "common/scene/scene_sections.h"

namespace isotrace {
namespace {

const std::vector<std::string>& kind_names() {
  static const std::vector<std::string> names = {"implicit", "sphere", "plane"};
  return names;
}

// The keys each kind takes besides the common ones; index as kind_names().
const std::vector<std::string>& kind_keys(Surface::Kind kind) {
  static const std::vector<std::string> keys[] = {
      {"f", "bounds", "lipschitz"}, {"center", "radius"}, {"normal", "offset"}};
  return keys[int(kind)];
}

// A key of another kind ("radius" on an implicit surface) gets a message naming that kind,
// since the fix is usually a missing `kind = ...` line, not a typo.
void check_surface_keys(const TomlTable& table, Surface::Kind kind) {
  std::vector<std::string> known = {"kind", "name", "material"};
  for (const std::string& key : kind_keys(kind)) known.push_back(key);
  const std::vector<std::string> unknown = table.unknown_keys(known);
  if (unknown.empty()) return;
  const std::string& key = unknown.front();
  for (size_t other = 0; other < kind_names().size(); ++other) {
    const auto& keys = kind_keys(Surface::Kind(other));
    if (std::find(keys.begin(), keys.end(), key) != keys.end())
      throw Error("'" + key + "' belongs to kind = \"" + kind_names()[other] +
                      "\" surfaces, but this surface is " + kind_names()[int(kind)] +
                      " (is kind = \"" + kind_names()[other] +
                      "\" missing?); keys here: " + join_names(known),
                  table.key_where(key), table.key_path(key));
  }
  table.require_known_keys(known);  // throws with "did you mean"
}

// Where the expression's first character is: one past the opening quote, or for a multi-line
// string past the three quotes and the newline that TOML trims after them. Escapes before an
// error's column would shift it; expressions rarely contain any.
SourceLocation expression_start(const TomlTable& table, std::string_view key,
                                std::string_view text) {
  SourceLocation at = table.where(key);
  size_t offset = 0;
  for (int line = 1; line < at.line && offset < text.size(); ++line) {
    const size_t newline = text.find('\n', offset);
    offset = newline == std::string_view::npos ? text.size() : newline + 1;
  }
  offset += size_t(std::max(at.column - 1, 0));
  if (offset >= text.size()) return at;
  const std::string_view rest = text.substr(offset);
  if (rest.starts_with("\"\"\"") || rest.starts_with("'''")) {
    if (rest.substr(3).starts_with("\n") || rest.substr(3).starts_with("\r\n"))
      return SourceLocation{at.file, at.line + 1, 1};
    return SourceLocation{at.file, at.line, at.column + 3};
  }
  if (rest.starts_with("\"") || rest.starts_with("'"))
    return SourceLocation{at.file, at.line, at.column + 1};
  return at;
}

void read_bounds(const TomlTable& table, Bounds& bounds) {
  table.require_known_keys(keys_of("bounds"));
  const bool sphere = table.has("center") || table.has("radius");
  const bool box = table.has("min") || table.has("max");
  if (sphere && box)
    table.fail("give either center and radius (a sphere) or min and max (a box), not both");
  if (!sphere && !box) table.fail("needs radius (a sphere around center) or min and max (a box)");
  if (sphere) {
    bounds.kind = Bounds::Kind::sphere;
    table.read("center", bounds.center);
    if (!table.read("radius", bounds.radius))
      table.fail("radius", "a sphere of bounds needs a radius");
    require_positive(table, "radius", bounds.radius);
    return;
  }
  bounds.kind = Bounds::Kind::box;
  if (!table.read("min", bounds.min)) table.fail("min", "a box of bounds needs min and max");
  if (!table.read("max", bounds.max)) table.fail("max", "a box of bounds needs min and max");
  for (int axis = 0; axis < 3; ++axis)
    if (!(bounds.min[axis] < bounds.max[axis]))
      table.fail("max", std::string("must exceed min on every axis; on ") + "xyz"[axis] + ": " +
                            number_text(bounds.max[axis]) + " <= " + number_text(bounds.min[axis]));
}

void read_material(const TomlTable& table, Material& material) {
  table.require_known_keys(keys_of("material"));
  if (table.read("color", material.color)) require_non_negative(table, "color", material.color);
  if (table.read("diffuse", material.diffuse))
    require_non_negative(table, "diffuse", material.diffuse);
  if (table.read("specular", material.specular))
    require_non_negative(table, "specular", material.specular);
  if (table.read("shininess", material.shininess))
    require_non_negative(table, "shininess", material.shininess);
  const auto read_weight = [&table](std::string_view key, double& weight) {
    if (table.read(key, weight) && !(weight >= 0.0 && weight <= 1.0))
      table.fail(key, "must lie in [0, 1] (a weight of the light), got " + number_text(weight));
  };
  read_weight("reflect", material.reflect);
  read_weight("refract", material.refract);
  if (table.read("ior", material.ior) && !(material.ior >= 1.0 && material.ior <= 4.0))
    table.fail("ior", "must lie in [1, 4] (an index of refraction, outside is 1), got " +
                          number_text(material.ior));
}

void read_implicit(const TomlTable& table, Surface& surface, std::string_view text) {
  if (!table.read("f", surface.f))
    table.fail("f", "an implicit surface needs f, the expression whose zero set it is");
  if (surface.f.find_first_not_of(" \t\r\n") == std::string::npos)
    table.fail("f", "the expression is empty");
  surface.f_where = expression_start(table, "f", text);
  auto bounds = table.table("bounds");
  if (!bounds)
    table.fail("bounds",
               "an implicit surface needs bounds = { center = [...], radius = ... } or "
               "{ min = [...], max = [...] }: marching happens inside them");
  read_bounds(*bounds, surface.bounds);
  // A bound on |grad f| inside the bounds, for sphere tracing (the `lipschitz` test); without
  // one that test bounds f's slope segment by segment instead.
  if (table.read("lipschitz", surface.lipschitz))
    require_positive(table, "lipschitz", surface.lipschitz);
}

void read_sphere(const TomlTable& table, Surface& surface) {
  table.read("center", surface.center);
  if (!table.read("radius", surface.radius)) table.fail("radius", "a sphere needs a radius");
  require_positive(table, "radius", surface.radius);
}

void read_plane(const TomlTable& table, Surface& surface) {
  table.read("normal", surface.normal);
  table.read("offset", surface.offset);
  const Vec3d& n = surface.normal;
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length < 1e-12) table.fail("normal", "must not be the zero vector");
  // Scaling both sides of dot(normal, p) = offset keeps the plane and gives every path a unit
  // normal, so shading and distances need no further normalisation.
  for (double& c : surface.normal) c /= length;
  surface.offset /= length;
}

}  // namespace

Surface read_surface(const TomlTable& table, int index, std::string_view text) {
  Surface surface;
  surface.where = table.where();
  surface.name = "surface[" + std::to_string(index) + "]";
  std::string kind = "implicit";
  if (table.read("kind", kind)) {
    const auto& names = kind_names();
    auto found = std::find(names.begin(), names.end(), kind);
    if (found == names.end())
      table.fail("kind", "unknown surface kind '" + kind + "'; expected one of: " +
                             join_names(names) + did_you_mean(kind, names));
    surface.kind = Surface::Kind(found - names.begin());
  }
  check_surface_keys(table, surface.kind);
  read_name(table, surface.name);
  if (auto material = table.table("material")) read_material(*material, surface.material);
  switch (surface.kind) {
    case Surface::Kind::implicit:
      read_implicit(table, surface, text);
      break;
    case Surface::Kind::sphere:
      read_sphere(table, surface);
      break;
    case Surface::Kind::plane:
      read_plane(table, surface);
      break;
  }
  return surface;
}

}  // namespace isotrace
