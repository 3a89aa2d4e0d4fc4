// The readers of each part of a scene file, one per TOML table. Each checks its keys, types and
// ranges and fills the model's fields, leaving the defaults of scene.h where the file is silent.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/scene/toml_table.h"

namespace isotrace {

// The keys each table takes, written once: the readers check against them and the top level
// uses them to say where a stray key belongs.
struct SectionKeys {
  std::string name;    // "march"
  std::string header;  // "[march]", "[[light]]"
  std::vector<std::string> keys;
};
const std::vector<SectionKeys>& section_keys();
const std::vector<std::string>& keys_of(std::string_view section);

void read_camera(const TomlTable& table, Camera& camera);
void read_image(const TomlTable& table, ImageSize& image);
void read_params(const TomlTable& table, std::vector<Param>& params);
void read_march(const TomlTable& table, MarchOptions& march);
void read_shading(const TomlTable& table, Shading& shading);
void read_light(const TomlTable& table, Light& light);

// One [[surface]] table; `index` names it "surface[index]" unless it has a name. `text` is the
// whole file, needed to find where the f string's characters start inside its quotes.
Surface read_surface(const TomlTable& table, int index, std::string_view text);

// A name (the scene's, a surface's): read as a string that must be non-empty and one line of
// text without control characters. Names are written into generated GLSL and CUDA comments,
// image metadata and reports; a TOML escape such as "\n" or "\u0000" in one would otherwise
// end a comment line there and put the rest of the name into the code. Returns whether the
// key was present.
bool read_name(const TomlTable& table, std::string& name);

// Shared range checks: each fails at `key` with a message saying what was expected.
void require_positive(const TomlTable& table, std::string_view key, double value);
void require_non_negative(const TomlTable& table, std::string_view key, double value);
void require_non_negative(const TomlTable& table, std::string_view key, const Vec3d& value);
void require_in_range(const TomlTable& table, std::string_view key, int value, int lo, int hi);

// Why `samples` cannot be image.samples (or --samples): it must be n^2 for n in
// [1, core::kMaxSamplesPerSide]; "" when it can.
std::string samples_problem(int samples);

}  // namespace isotrace
