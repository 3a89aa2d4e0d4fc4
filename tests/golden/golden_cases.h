// The golden cases and their tolerances, read from tests/golden/tolerances.toml, so that a
// tolerance is changed in one reviewed place and never inside the test code.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace isotrace::golden {

struct Tolerance {
  double max_abs_dz = 0;          // on pixels both frames hit, scene units
  size_t max_hit_mismatches = 0;  // pixels
  double max_rgb_rmse = 0;        // clamped linear colour
};

struct GoldenCase {
  std::string name;   // the table name: golden file tests/golden/<name>.exr
  std::string scene;  // scene file, relative to the repository root
  int width = 0, height = 0;
  std::vector<std::string> paths;  // paths checked against the golden
  Tolerance tolerance;             // for every path unless overridden
  std::map<std::string, Tolerance> path_tolerance;

  const Tolerance& tolerance_for(const std::string& path) const {
    auto it = path_tolerance.find(path);
    return it == path_tolerance.end() ? tolerance : it->second;
  }
};

// Throws isotrace::Error (file, line, key) on a malformed file.
std::vector<GoldenCase> load_golden_cases(const std::string& toml_path);

}  // namespace isotrace::golden
