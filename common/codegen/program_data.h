// The data of a plan's GPU program, described once (common/codegen/data_layout.h): the scene
// (core::SceneData, field for field as common/march/scene_data.h declares it, so the marcher
// reads `sc.march.step` in either language) and the scene's parameters (ParamData, one float
// per parameter, read by the generated surface code as `params.p_<name>`).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/codegen/data_layout.h"
#include "common/march/extra_rays.h"
#include "common/march/scene_data.h"
#include "common/scene/scene.h"

namespace isotrace::codegen {

// SceneData with room for `surfaces` surfaces and `lights` lights. With the core's own
// capacities (core::kMaxSurfaces, core::kMaxLights) its C layout is that of
// core::SceneData<float> byte for byte (a test checks every leaf against offsetof).
DataTypeRef scene_data_type(int surfaces, int lights);
DataTypeRef scene_data_type_of_core();

// The values of `sd` (its surface_count surfaces and light_count lights).
DataValue scene_data_value(const core::SceneData<float>& sd);

// core::ExtraRaysData with room for `surfaces` surfaces' optics (the core's own capacity:
// the layout of core::ExtraRaysData<float> byte for byte), and the values of `xr`'s first
// `surfaces` of them.
DataTypeRef extra_rays_data_type(int surfaces);
DataTypeRef extra_rays_data_type_of_core();
DataValue extra_rays_data_value(const core::ExtraRaysData<float>& xr, int surfaces);

// The parameters as a record of their own, "p_<name>" each, in the plan's order (the index an
// expression's Op::param carries); null when the plan has none (GLSL has no empty records).
DataTypeRef param_data_type(const std::vector<Param>& params);
DataValue param_data_value(const std::vector<Param>& params);

// The name of parameter `name` inside ParamData: a prefix keeps a parameter called `sample` or
// `in` from colliding with a keyword of either language.
std::string param_field(const std::string& name);

// The core's named integer constants that the GLSL marcher needs as they are spelled in
// scene_data.h (kSurfaceSphere, kBoundsBox, ...); the CUDA kernel includes the core instead.
std::vector<std::pair<std::string, int>> core_int_constants();

}  // namespace isotrace::codegen
