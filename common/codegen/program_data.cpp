#include "common/codegen/program_data.h"

namespace isotrace::codegen {
namespace {

DataField field(std::string name, DataTypeRef type, std::string comment = "") {
  return DataField{std::move(name), std::move(type), std::move(comment)};
}

template <class R>
DataValue vec(const core::Vec3<R>& v) {
  return vec3_value(v.x, v.y, v.z);
}

// The scalar and vector leaves of the program's precision: the records below are then
// core::SceneData<float> or core::SceneData<double>, field for field.
DataTypeRef real(Precision p) {
  return p == Precision::f64 ? f64_type() : f32_type();
}

DataTypeRef real3(Precision p) {
  return p == Precision::f64 ? dvec3_type() : vec3_type();
}

// One record type per precision, made once.
template <class Make>
DataTypeRef per_precision(Precision p, Make make) {
  static const DataTypeRef types[2] = {make(Precision::f32), make(Precision::f64)};
  return types[p == Precision::f64 ? 1 : 0];
}

DataValue num(double v) {
  return number_value(v);
}

// The records of scene_data.h, in its order and with its field names.
DataTypeRef camera_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type(
        "CameraData",
        {field("eye", real3(p)), field("forward", real3(p)), field("right", real3(p)),
         field("up", real3(p), "up' = cross(right, forward), not the scene's up hint"),
         field("tan_half_fov_y", real(p))},
        true);
  });
}

DataTypeRef march_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type(
        "MarchData",
        {field("step", real(p), "fixed marching step in t"),
         field("tolerance", real(p), "final bracket width in t"),
         field("validity_shrink", real(p), "a valid root's end |f| is at most this of its start"),
         field("shadow_bias", real(p), "shadow rays start this far off the surface"),
         field("max_refine", i32_type(), "iteration cap of the refiner"),
         field("max_steps", i32_type(), "cap on marching intervals per surface and ray"),
         field("max_split", i32_type(), "depth of the bracket search")},
        true);
  });
}

DataTypeRef light_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type("LightData", {field("position", real3(p)), field("color", real3(p))}, true);
  });
}

DataTypeRef material_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type("MaterialData",
                       {field("color", real3(p)), field("diffuse", real(p)),
                        field("specular", real(p)), field("shininess", real(p))},
                       true);
  });
}

DataTypeRef surface_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type(
        "SurfaceData",
        {field("kind", i32_type(), "kSurfaceImplicit, kSurfaceSphere or kSurfacePlane"),
         field("bounds_kind", i32_type(), "kBoundsSphere or kBoundsBox; implicit surfaces only"),
         field("bounds_center", real3(p)), field("bounds_radius", real(p)),
         field("box_min", real3(p)), field("box_max", real3(p)),
         field("center", real3(p), "analytic sphere"), field("radius", real(p)),
         field("normal", real3(p), "analytic plane dot(normal, p) = offset, unit normal"),
         field("offset", real(p)),
         field("lipschitz", real(p), "a stated bound on |grad f|; 0: none"),
         field("frame_origin", real3(p), "origin of the frame f is evaluated in"),
         field("view_origin", real3(p), "primary rays: eye + view_t forward - frame_origin"),
         field("view_t", real(p), "primary rays: dot(frame_origin - eye, forward)"),
         field("material", material_type(p))},
        true);
  });
}

}  // namespace

DataTypeRef scene_data_type(int surfaces, int lights, Precision p) {
  return record_type(
      "SceneData",
      {field("camera", camera_type(p)), field("width", i32_type(), "image size in pixels"),
       field("height", i32_type()), field("march", march_type(p)), field("background", real3(p)),
       field("ambient", real(p)), field("shadows", i32_type(), "trace shadow rays"),
       field("highlight_invalid", i32_type(), "paint invalid-first rays magenta"),
       field("light_count", i32_type()), field("surface_count", i32_type()),
       field("surfaces", array_type(surface_type(p), surfaces)),
       field("lights", array_type(light_type(p), lights), "last: scene_data.h says why")},
      true);
}

DataTypeRef scene_data_type_of_core(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return scene_data_type(core::kMaxSurfaces, core::kMaxLights, p);
  });
}

template <class R>
DataValue scene_data_value(const core::SceneData<R>& sd) {
  const core::CameraData<R>& c = sd.camera;
  const core::MarchData<R>& m = sd.march;
  std::vector<DataValue> lights, surfaces;
  for (int i = 0; i < sd.light_count; ++i)
    lights.push_back(parts_value({vec(sd.lights[i].position), vec(sd.lights[i].color)}));
  for (int k = 0; k < sd.surface_count; ++k) {
    const core::SurfaceData<R>& s = sd.surfaces[k];
    const core::MaterialData<R>& mat = s.material;
    surfaces.push_back(parts_value(
        {num(s.kind), num(s.bounds_kind), vec(s.bounds_center), num(s.bounds_radius),
         vec(s.box_min), vec(s.box_max), vec(s.center), num(s.radius), vec(s.normal), num(s.offset),
         num(s.lipschitz), vec(s.frame_origin), vec(s.view_origin), num(s.view_t),
         parts_value({vec(mat.color), num(mat.diffuse), num(mat.specular), num(mat.shininess)})}));
  }
  return parts_value(
      {parts_value({vec(c.eye), vec(c.forward), vec(c.right), vec(c.up), num(c.tan_half_fov_y)}),
       num(sd.width), num(sd.height),
       parts_value({num(m.step), num(m.tolerance), num(m.validity_shrink), num(m.shadow_bias),
                    num(m.max_refine), num(m.max_steps), num(m.max_split)}),
       vec(sd.background), num(sd.ambient), num(sd.shadows), num(sd.highlight_invalid),
       num(sd.light_count), num(sd.surface_count), parts_value(std::move(surfaces)),
       parts_value(std::move(lights))});
}

namespace {

DataTypeRef optics_type(Precision precision) {
  return per_precision(precision, [](Precision p) {
    return record_type("OpticsData",
                       {field("reflect", real(p), "mirror weight"),
                        field("refract", real(p), "transmission weight"),
                        field("ior", real(p), "index of refraction inside (f < 0)")},
                       true);
  });
}

}  // namespace

template DataValue scene_data_value(const core::SceneData<float>&);
template DataValue scene_data_value(const core::SceneData<double>&);

DataTypeRef extra_rays_data_type(int surfaces, Precision p) {
  return record_type(
      "ExtraRaysData",
      {field("samples_per_side", i32_type(), "n: n x n samples per pixel"),
       field("max_bounces", i32_type(), "secondary rays along any path"),
       field("bias", real(p), "secondary rays start bias * max(1, t) off the surface"),
       field("optics", array_type(optics_type(p), surfaces))},
      true);
}

DataTypeRef extra_rays_data_type_of_core(Precision precision) {
  return per_precision(precision,
                       [](Precision p) { return extra_rays_data_type(core::kMaxSurfaces, p); });
}

template <class R>
DataValue extra_rays_data_value(const core::ExtraRaysData<R>& xr, int surfaces) {
  std::vector<DataValue> optics;
  for (int k = 0; k < surfaces && k < core::kMaxSurfaces; ++k)
    optics.push_back(
        parts_value({num(xr.optics[k].reflect), num(xr.optics[k].refract), num(xr.optics[k].ior)}));
  return parts_value({num(xr.samples_per_side), num(xr.max_bounces), num(xr.bias),
                      parts_value(std::move(optics))});
}

template DataValue extra_rays_data_value(const core::ExtraRaysData<float>&, int);
template DataValue extra_rays_data_value(const core::ExtraRaysData<double>&, int);

std::string param_field(const std::string& name) {
  return "p_" + name;
}

DataTypeRef param_data_type(const std::vector<Param>& params, Precision precision) {
  if (params.empty()) return nullptr;
  std::vector<DataField> fields;
  for (const Param& p : params) fields.push_back(field(param_field(p.name), real(precision)));
  return record_type("ParamData", std::move(fields), false);
}

DataValue param_data_value(const std::vector<Param>& params, Precision precision) {
  std::vector<DataValue> parts;
  for (const Param& p : params)
    parts.push_back(num(precision == Precision::f64 ? p.value : static_cast<float>(p.value)));
  return parts_value(std::move(parts));
}

std::vector<std::pair<std::string, int>> core_int_constants() {
  return {{"kSurfaceImplicit", core::kSurfaceImplicit},
          {"kSurfaceSphere", core::kSurfaceSphere},
          {"kSurfacePlane", core::kSurfacePlane},
          {"kBoundsSphere", core::kBoundsSphere},
          {"kBoundsBox", core::kBoundsBox},
          {"kValidityNarrowing", core::kValidityNarrowing}};
}

}  // namespace isotrace::codegen
