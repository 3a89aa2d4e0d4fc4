// Shared by the GLSL tests: where the scenes are, plans at test size, and the agreement of a
// GLSL frame with the cpu path's, in the figures the agreement limits hold.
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
#include "tests/support/scene_files.h"

namespace isotrace::glsl_test {

using test_support::plan_of;
using test_support::scene_files;
using test_support::source_root;

inline Frame cpu_frame(const Plan& plan) {
  CpuRenderOptions options;
  return CpuPath(options).render(plan, {}).frame;
}

inline bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace isotrace::glsl_test
