// Shared by every test area that reads the repository's scenes: where the sources are (also
// from a GPU bundle), which scene files exist, and plans at test size.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace::test_support {

// The repository root: $ISOTRACE_SOURCE_DIR when set (a bundle on a GPU host carries scenes/
// and common/march/ and sets it), else the source tree this binary was built from.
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

// The scenes of a sweep whose time goes to code the sanitizers do not instrument (Mesa's
// compiler and rasteriser on llvmpipe, a program the host compiler builds at test time): all of
// them, except in the sanitizer build (the asan preset defines ISOTRACE_SANITIZED_BUILD), which
// takes the poster's scenes and every fourth of the others. Our side of each frame (plan,
// generated source, read-back, comparison) is the same code on every scene; the default build
// runs every scene.
#ifdef ISOTRACE_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
inline std::vector<std::filesystem::path> sanitizer_sample(
    std::vector<std::filesystem::path> files) {
#ifdef ISOTRACE_SANITIZED_BUILD
  std::vector<std::filesystem::path> sample;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (i % 4 == 0 || files[i].parent_path().filename() == "poster") sample.push_back(files[i]);
  return sample;
#else
  return files;
#endif
}

// A test name for a scene file, "FOLDER_STEM" with every other character '_' (GoogleTest
// accepts letters, digits and '_' only), for the sweeps parameterised over scene_files().
inline std::string scene_param_name(const std::filesystem::path& file) {
  std::string n = file.parent_path().filename().string() + "_" + file.stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

// The heavy scenes (scenes/heavy/: 75 exponentials, a polynomial of degree 50, eight sines).
// The sweeps over every method run them in their own configuration only, and the never-missing
// sweep at a smaller size: every method of them costs the host compiler, llvmpipe or the cpu
// path minutes (blobby-75: 100 s of twin compiles, 146 s of interval arithmetic at 160x90),
// and every method is held to the same promise on every other scene.
inline bool is_heavy_scene(const std::filesystem::path& file) {
  return file.parent_path().filename() == "heavy";
}

// The plan of a scene given relative to the root, at width x height when width > 0 (with the
// scene's own samples per pixel).
inline Plan plan_of(const std::string& relative_path, int width = 0, int height = 0) {
  Scene scene = load_scene((source_root() / relative_path).string());
  if (width > 0) scene.image = {width, height, scene.image.samples};
  return make_plan(scene);
}

}  // namespace isotrace::test_support
