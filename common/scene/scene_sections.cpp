#include "common/scene/scene_sections.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/image/image_limits.h"
#include "common/march/extra_rays.h"
#include "common/march/method_names.h"
#include "common/march/scene_data.h"
#include "common/scene/key_suggestion.h"
#include "common/scene/scene_limits.h"
#include "common/text/printable_text.h"

namespace isotrace {
namespace {

double length(const Vec3d& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

bool is_identifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

}  // namespace

const std::vector<SectionKeys>& section_keys() {
  static const std::vector<SectionKeys> sections = {
      {"camera", "[camera]", {"eye", "target", "up", "fov_y"}},
      {"image", "[image]", {"width", "height", "samples"}},
      {"march",
       "[march]",
       {"step", "test", "refine", "tolerance", "max_refine", "max_steps", "max_split",
        "validity_shrink", "frame"}},
      {"shading",
       "[shading]",
       {"background", "ambient", "shadows", "max_bounces", "secondary_bias"}},
      {"light", "[[light]]", {"position", "color"}},
      {"surface",
       "[[surface]]",
       {"kind", "name", "material", "f", "bounds", "center", "radius", "normal", "offset"}},
      {"bounds", "a surface's bounds", {"center", "radius", "min", "max"}},
      {"material",
       "a surface's material",
       {"color", "diffuse", "specular", "shininess", "reflect", "refract", "ior"}},
  };
  return sections;
}

const std::vector<std::string>& keys_of(std::string_view section) {
  for (const SectionKeys& s : section_keys())
    if (s.name == section) return s.keys;
  throw std::logic_error("no key list for section " + std::string(section));
}

bool read_name(const TomlTable& table, std::string& name) {
  if (!table.read("name", name)) return false;
  if (name.empty()) table.fail("name", "must not be empty");
  // Decoded with the messages' own UTF-8 reader (common/text/printable_text.h), so that what
  // is refused here is exactly what a message would have to escape.
  int character = 0;
  for (std::size_t i = 0; i < name.size();) {
    unsigned code = 0;
    const std::size_t length = utf8_character_length(name, i, &code);
    ++character;
    if (length == 0) {
      table.fail("name", "must be valid UTF-8; character " + std::to_string(character) + " is not");
    }
    // C0 controls and DEL, and the C1 controls U+0080..U+009F.
    if (code < 0x20 || (code >= 0x7F && code < 0xA0)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "U+%04X", code);
      table.fail("name", "must be one line of text without control characters; character " +
                             std::to_string(character) + " is " + hex);
    }
    i += length;
  }
  return true;
}

void require_positive(const TomlTable& table, std::string_view key, double value) {
  if (!(value > 0.0)) table.fail(key, "must be positive, got " + number_text(value));
}

void require_non_negative(const TomlTable& table, std::string_view key, double value) {
  if (value < 0.0) table.fail(key, "must not be negative, got " + number_text(value));
}

void require_non_negative(const TomlTable& table, std::string_view key, const Vec3d& value) {
  for (double v : value)
    if (v < 0.0) table.fail(key, "components must not be negative, got " + number_text(v));
}

void require_in_range(const TomlTable& table, std::string_view key, int value, int lo, int hi) {
  if (value < lo || value > hi)
    table.fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                        ", got " + std::to_string(value));
}

void read_camera(const TomlTable& table, Camera& camera) {
  table.require_known_keys(keys_of("camera"));
  table.read("eye", camera.eye);
  table.read("target", camera.target);
  table.read("up", camera.up);
  if (table.read("fov_y", camera.fov_y) && !(camera.fov_y > 0.0 && camera.fov_y < 180.0))
    table.fail("fov_y",
               "must lie strictly between 0 and 180 degrees, got " + number_text(camera.fov_y));
  // A degenerate basis would give NaN directions for every pixel; say so here instead.
  const Vec3d forward{camera.target[0] - camera.eye[0], camera.target[1] - camera.eye[1],
                      camera.target[2] - camera.eye[2]};
  if (length(forward) < 1e-12)
    table.fail(table.has("target") ? "target" : "eye", "eye and target coincide");
  if (length(camera.up) < 1e-12) table.fail("up", "must not be the zero vector");
  if (length(cross(forward, camera.up)) < 1e-9 * length(forward) * length(camera.up))
    table.fail(table.has("up") ? "up" : "target", "up is parallel to the view direction");
}

void read_image(const TomlTable& table, ImageSize& image) {
  table.require_known_keys(keys_of("image"));
  // The caps keep a typo such as 12800000 from becoming a multi-gigabyte allocation.
  if (table.read("width", image.width))
    require_in_range(table, "width", image.width, 1, kMaxImageSide);
  if (table.read("height", image.height))
    require_in_range(table, "height", image.height, 1, kMaxImageSide);
  const std::string problem = image_size_problem(image.width, image.height);
  if (!problem.empty()) table.fail(table.has("height") ? "height" : "width", problem);
  if (table.read("samples", image.samples)) {
    const std::string why = samples_problem(image.samples);
    if (!why.empty()) table.fail("samples", why);
  }
}

void read_params(const TomlTable& table, std::vector<Param>& params) {
  // Every key is a parameter name, so there is no list of known keys to check against.
  // The count is checked first, before any name is looked at: a file of a million params
  // fails here at once.
  if (table.size() > std::size_t(kMaxParams)) {
    const std::vector<std::string> names = table.unknown_keys({});
    const std::string& extra = names[std::size_t(kMaxParams)];
    throw Error("at most " + std::to_string(kMaxParams) + " params are supported, [params] has " +
                    std::to_string(names.size()),
                table.key_where(extra), table.key_path(extra));
  }
  const std::vector<std::string> names = table.unknown_keys({});
  for (const std::string& name : names) {
    if (!is_identifier(name))
      table.fail(name, "parameter names must be identifiers (letters, digits, _)");
    if (name.size() > kMaxParamNameLength)
      throw Error("parameter names may have at most " + std::to_string(kMaxParamNameLength) +
                      " characters, this one has " + std::to_string(name.size()),
                  table.key_where(name), table.key_path(name));
    if (name == "x" || name == "y" || name == "z")
      table.fail(name, "'" + name + "' is a coordinate variable and cannot be a parameter");
    Param param{name, 0.0};
    table.read(name, param.value);
    params.push_back(param);
  }
}

void read_march(const TomlTable& table, MarchOptions& march) {
  table.require_known_keys(keys_of("march"));
  if (table.read("step", march.step)) require_positive(table, "step", march.step);
  if (table.read("tolerance", march.tolerance))
    require_positive(table, "tolerance", march.tolerance);
  std::string name;
  if (table.read("test", name)) {
    auto test = parse_interval_test(name);
    if (!test)
      table.fail("test", "unknown interval test '" + name +
                             "'; expected one of: " + join_names(interval_test_names()) +
                             did_you_mean(name, interval_test_names()));
    march.test = *test;
  }
  if (table.read("refine", name)) {
    auto refiner = parse_refiner(name);
    if (!refiner)
      table.fail("refine", "unknown refiner '" + name + "'; expected one of: " +
                               join_names(refiner_names()) + did_you_mean(name, refiner_names()));
    march.refine = *refiner;
  }
  // Upper caps bound the work per ray whatever the file says (every loop bounded).
  if (table.read("max_refine", march.max_refine))
    require_in_range(table, "max_refine", march.max_refine, 1, 1000);
  if (table.read("max_steps", march.max_steps))
    require_in_range(table, "max_steps", march.max_steps, 1, 1000000);
  if (table.read("max_split", march.max_split))
    require_in_range(table, "max_split", march.max_split, 0, core::kMaxSplitDepth);
  if (table.read("validity_shrink", march.validity_shrink) &&
      !(march.validity_shrink > 0.0 && march.validity_shrink < 1.0))
    table.fail("validity_shrink",
               "must lie strictly between 0 and 1, got " + number_text(march.validity_shrink));
  if (table.read("frame", name)) {
    auto frame = parse_surface_frame(name);
    if (!frame)
      table.fail("frame", "unknown frame '" + name +
                              "'; expected one of: " + join_names(surface_frame_names()) +
                              did_you_mean(name, surface_frame_names()));
    march.frame = *frame;
  }
}

void read_shading(const TomlTable& table, Shading& shading) {
  table.require_known_keys(keys_of("shading"));
  if (table.read("background", shading.background))
    require_non_negative(table, "background", shading.background);
  if (table.read("ambient", shading.ambient))
    require_non_negative(table, "ambient", shading.ambient);
  table.read("shadows", shading.shadows);
  if (table.read("max_bounces", shading.max_bounces))
    require_in_range(table, "max_bounces", shading.max_bounces, 0, core::kMaxBounces);
  if (table.read("secondary_bias", shading.secondary_bias))
    require_positive(table, "secondary_bias", shading.secondary_bias);
}

std::string samples_problem(int samples) {
  for (int n = 1; n <= core::kMaxSamplesPerSide; ++n)
    if (n * n == samples) return "";
  std::string squares;
  for (int n = 1; n <= core::kMaxSamplesPerSide; ++n)
    squares += (n > 1 ? ", " : "") + std::to_string(n * n);
  return "must be a square number of samples per pixel (one of " + squares + "), got " +
         std::to_string(samples);
}

void read_light(const TomlTable& table, Light& light) {
  table.require_known_keys(keys_of("light"));
  table.read("position", light.position);
  if (table.read("color", light.color)) require_non_negative(table, "color", light.color);
}

}  // namespace isotrace
