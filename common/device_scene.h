// Builds the marching core's fixed-size scene description (core::SceneData, march_core.h) from a
// Plan. Every path fills it here (the cpu path and the reference directly, the GPU paths through
// the generated program's data), so that the camera basis, the march constants and the surface
// data are derived once, the same way for all.
#pragma once

#include "common/march/extra_rays.h"
#include "common/march/scene_data.h"
#include "common/plan.h"

namespace isotrace {

// What a render asks for beyond the plan.
struct SceneDataOptions {
  // Paint rays that met an invalid root before their first hit magenta. Also on when the
  // plan's Shading::highlight_invalid (set by --highlight-invalid) is.
  bool highlight_invalid = false;
};

// Throws isotrace::Error when the plan exceeds the core's fixed limits.
// Instantiated for float (the rendering paths) and double (tests, reference experiments).
template <class R>
core::SceneData<R> make_scene_data(const Plan& plan, const SceneDataOptions& options = {});

extern template core::SceneData<float> make_scene_data<float>(const Plan&, const SceneDataOptions&);
extern template core::SceneData<double> make_scene_data<double>(const Plan&,
                                                                const SceneDataOptions&);

// The samples and the secondary rays of a plan that needs them (Plan::needs_extra_rays):
// max_bounces is 0 where no material passes light on. Throws isotrace::Error when the plan
// exceeds the core's caps.
template <class R>
core::ExtraRaysData<R> make_extra_rays_data(const Plan& plan);

extern template core::ExtraRaysData<float> make_extra_rays_data<float>(const Plan&);
extern template core::ExtraRaysData<double> make_extra_rays_data<double>(const Plan&);

}  // namespace isotrace
