// Shared by the GLSL tests: where the scenes are, plans at test size, and the agreement of a
// GLSL frame with the cpu path's, in the figures issue 4 sets limits on.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/cpu/cpu_path.h"
#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace::glsl_test {

// The repository root: $ISOTRACE_SOURCE_DIR when set (a GPU bundle sets it), else the source
// tree this binary was built from.
inline std::filesystem::path source_root() {
  if (const char* dir = std::getenv("ISOTRACE_SOURCE_DIR"); dir && *dir) return dir;
  return ISOTRACE_SOURCE_DIR;
}

// Every scene file under scenes/, recursively, sorted.
inline std::vector<std::filesystem::path> scene_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = source_root() / "scenes";
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline Plan plan_of(const std::string& relative_path, int width = 0, int height = 0) {
  Scene scene = load_scene((source_root() / relative_path).string());
  if (width > 0) scene.image = {width, height};
  return make_plan(scene);
}

inline Frame cpu_frame(const Plan& plan) {
  CpuRenderOptions options;
  options.progress = false;
  return CpuPath(options).render(plan, {}).frame;
}

inline bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace isotrace::glsl_test
