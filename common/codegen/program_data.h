// The data of a plan's GPU program, described once (common/codegen/data_layout.h): the scene
// (core::SceneData, field for field as common/march/scene_data.h declares it, so the marcher
// reads `sc.march.step` in either language) and the scene's parameters (ParamData, one number
// per parameter, read by the generated surface code as `params.p_<name>`). Every real number
// of them is of the program's precision (--precision: common/codegen/target.h): float, or
// double for core::SceneData<double>.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/codegen/data_layout.h"
#include "common/codegen/target.h"
#include "common/march/extra_rays.h"
#include "common/march/scene_data.h"
#include "common/scene/scene.h"

namespace isotrace::codegen {

// SceneData with room for `surfaces` surfaces and `lights` lights. With the core's own
// capacities (core::kMaxSurfaces, core::kMaxLights) its C layout is that of
// core::SceneData<float> (or <double>) byte for byte (a test checks every leaf against offsetof).
DataTypeRef scene_data_type(int surfaces, int lights, Precision p = Precision::f32);
DataTypeRef scene_data_type_of_core(Precision p = Precision::f32);

// The values of `sd` (its surface_count surfaces and light_count lights); R float or double.
template <class R>
DataValue scene_data_value(const core::SceneData<R>& sd);

// core::ExtraRaysData with room for `surfaces` surfaces' optics (the core's own capacity:
// the layout of core::ExtraRaysData<float> (or <double>) byte for byte), and the values of
// `xr`'s first `surfaces` of them.
DataTypeRef extra_rays_data_type(int surfaces, Precision p = Precision::f32);
DataTypeRef extra_rays_data_type_of_core(Precision p = Precision::f32);
template <class R>
DataValue extra_rays_data_value(const core::ExtraRaysData<R>& xr, int surfaces);

// The parameters as a record of their own, "p_<name>" each, in the plan's order (the index an
// expression's Op::param carries); null when the plan has none (GLSL has no empty records).
// A value is rounded to float for a float program, kept whole for a double one.
DataTypeRef param_data_type(const std::vector<Param>& params, Precision p = Precision::f32);
DataValue param_data_value(const std::vector<Param>& params, Precision p = Precision::f32);

// The name of parameter `name` inside ParamData: a prefix keeps a parameter called `sample` or
// `in` from colliding with a keyword of either language.
std::string param_field(const std::string& name);

// The core's named integer constants that the GLSL marcher needs as they are spelled in
// scene_data.h (kSurfaceSphere, kBoundsBox, ...); the CUDA kernel includes the core instead.
std::vector<std::pair<std::string, int>> core_int_constants();

}  // namespace isotrace::codegen
