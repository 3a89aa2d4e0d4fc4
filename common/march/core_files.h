// The files of the marching core, in include order, as paths from the repository root: the
// include names they use for each other. The CUDA path hands exactly these to NVRTC as in-memory
// headers (nvrtcCreateProgram's headerNames), so the kernel compiles the very source the cpu path
// compiles.
#pragma once

namespace isotrace {

inline constexpr const char* kMarchCoreFiles[] = {
    "common/march/methods.h",        "common/march/core_math.h",  "common/march/vec.h",
    "common/march/scene_data.h",     "common/march/camera.h",     "common/march/geometry.h",
    "common/march/interval_tests.h", "common/march/refiners.h",   "common/march/shade.h",
    "common/march/march_core.h",     "common/march/extra_rays.h", "common/march/secondary.h",
    "common/march/supersample.h",
};

}  // namespace isotrace
