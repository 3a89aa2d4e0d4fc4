#include "common/codegen/program_data.h"

namespace isotrace::codegen {
namespace {

DataField field(std::string name, DataTypeRef type, std::string comment = "") {
  return DataField{std::move(name), std::move(type), std::move(comment)};
}

DataValue vec(const core::Vec3f& v) {
  return vec3_value(v.x, v.y, v.z);
}

DataValue num(double v) {
  return number_value(v);
}

// The records of scene_data.h, in its order and with its field names.
DataTypeRef camera_type() {
  static const DataTypeRef t = record_type(
      "CameraData",
      {field("eye", vec3_type()), field("forward", vec3_type()), field("right", vec3_type()),
       field("up", vec3_type(), "up' = cross(right, forward), not the scene's up hint"),
       field("tan_half_fov_y", f32_type())},
      true);
  return t;
}

DataTypeRef march_type() {
  static const DataTypeRef t = record_type(
      "MarchData",
      {field("step", f32_type(), "fixed marching step in t"),
       field("tolerance", f32_type(), "final bracket width in t"),
       field("validity_shrink", f32_type(), "a valid root's end |f| is at most this of its start"),
       field("shadow_bias", f32_type(), "shadow rays start this far off the surface"),
       field("max_refine", i32_type(), "iteration cap of the refiner"),
       field("max_steps", i32_type(), "cap on marching intervals per surface and ray"),
       field("max_split", i32_type(), "depth of the bracket search")},
      true);
  return t;
}

DataTypeRef light_type() {
  static const DataTypeRef t =
      record_type("LightData", {field("position", vec3_type()), field("color", vec3_type())}, true);
  return t;
}

DataTypeRef material_type() {
  static const DataTypeRef t = record_type(
      "MaterialData",
      {field("color", vec3_type()), field("diffuse", f32_type()), field("specular", f32_type()),
       field("shininess", f32_type())},
      true);
  return t;
}

DataTypeRef surface_type() {
  static const DataTypeRef t = record_type(
      "SurfaceData",
      {field("kind", i32_type(), "kSurfaceImplicit, kSurfaceSphere or kSurfacePlane"),
       field("bounds_kind", i32_type(), "kBoundsSphere or kBoundsBox; implicit surfaces only"),
       field("bounds_center", vec3_type()), field("bounds_radius", f32_type()),
       field("box_min", vec3_type()), field("box_max", vec3_type()),
       field("center", vec3_type(), "analytic sphere"), field("radius", f32_type()),
       field("normal", vec3_type(), "analytic plane dot(normal, p) = offset, unit normal"),
       field("offset", f32_type()),
       field("lipschitz", f32_type(), "a stated bound on |grad f|; 0: none"),
       field("frame_origin", vec3_type(), "origin of the frame f is evaluated in"),
       field("view_origin", vec3_type(), "primary rays: eye + view_t forward - frame_origin"),
       field("view_t", f32_type(), "primary rays: dot(frame_origin - eye, forward)"),
       field("material", material_type())},
      true);
  return t;
}

}  // namespace

DataTypeRef scene_data_type(int surfaces, int lights) {
  return record_type(
      "SceneData",
      {field("camera", camera_type()), field("width", i32_type(), "image size in pixels"),
       field("height", i32_type()), field("march", march_type()),
       field("background", vec3_type()), field("ambient", f32_type()),
       field("shadows", i32_type(), "trace shadow rays"),
       field("highlight_invalid", i32_type(), "paint invalid-first rays magenta"),
       field("light_count", i32_type()), field("lights", array_type(light_type(), lights)),
       field("surface_count", i32_type()), field("surfaces", array_type(surface_type(), surfaces))},
      true);
}

DataTypeRef scene_data_type_of_core() {
  static const DataTypeRef t = scene_data_type(core::kMaxSurfaces, core::kMaxLights);
  return t;
}

DataValue scene_data_value(const core::SceneData<float>& sd) {
  const core::CameraData<float>& c = sd.camera;
  const core::MarchData<float>& m = sd.march;
  std::vector<DataValue> lights, surfaces;
  for (int i = 0; i < sd.light_count; ++i)
    lights.push_back(parts_value({vec(sd.lights[i].position), vec(sd.lights[i].color)}));
  for (int k = 0; k < sd.surface_count; ++k) {
    const core::SurfaceData<float>& s = sd.surfaces[k];
    const core::MaterialData<float>& mat = s.material;
    surfaces.push_back(parts_value(
        {num(s.kind), num(s.bounds_kind), vec(s.bounds_center), num(s.bounds_radius),
         vec(s.box_min), vec(s.box_max), vec(s.center), num(s.radius), vec(s.normal),
         num(s.offset), num(s.lipschitz), vec(s.frame_origin), vec(s.view_origin),
         num(s.view_t),
         parts_value({vec(mat.color), num(mat.diffuse), num(mat.specular), num(mat.shininess)})}));
  }
  return parts_value(
      {parts_value({vec(c.eye), vec(c.forward), vec(c.right), vec(c.up), num(c.tan_half_fov_y)}),
       num(sd.width), num(sd.height),
       parts_value({num(m.step), num(m.tolerance), num(m.validity_shrink), num(m.shadow_bias),
                    num(m.max_refine), num(m.max_steps), num(m.max_split)}),
       vec(sd.background), num(sd.ambient), num(sd.shadows), num(sd.highlight_invalid),
       num(sd.light_count), parts_value(std::move(lights)), num(sd.surface_count),
       parts_value(std::move(surfaces))});
}

namespace {

DataTypeRef optics_type() {
  static const DataTypeRef t = record_type(
      "OpticsData",
      {field("reflect", f32_type(), "mirror weight"),
       field("refract", f32_type(), "transmission weight"),
       field("ior", f32_type(), "index of refraction inside (f < 0)")},
      true);
  return t;
}

}  // namespace

DataTypeRef extra_rays_data_type(int surfaces) {
  return record_type(
      "ExtraRaysData",
      {field("samples_per_side", i32_type(), "n: n x n samples per pixel"),
       field("max_bounces", i32_type(), "secondary rays along any path"),
       field("bias", f32_type(), "secondary rays start bias * max(1, t) off the surface"),
       field("optics", array_type(optics_type(), surfaces))},
      true);
}

DataTypeRef extra_rays_data_type_of_core() {
  static const DataTypeRef t = extra_rays_data_type(core::kMaxSurfaces);
  return t;
}

DataValue extra_rays_data_value(const core::ExtraRaysData<float>& xr, int surfaces) {
  std::vector<DataValue> optics;
  for (int k = 0; k < surfaces && k < core::kMaxSurfaces; ++k)
    optics.push_back(
        parts_value({num(xr.optics[k].reflect), num(xr.optics[k].refract), num(xr.optics[k].ior)}));
  return parts_value({num(xr.samples_per_side), num(xr.max_bounces), num(xr.bias),
                      parts_value(std::move(optics))});
}

std::string param_field(const std::string& name) {
  return "p_" + name;
}

DataTypeRef param_data_type(const std::vector<Param>& params) {
  if (params.empty()) return nullptr;
  std::vector<DataField> fields;
  for (const Param& p : params) fields.push_back(field(param_field(p.name), f32_type()));
  return record_type("ParamData", std::move(fields), false);
}

DataValue param_data_value(const std::vector<Param>& params) {
  std::vector<DataValue> parts;
  for (const Param& p : params) parts.push_back(num(static_cast<float>(p.value)));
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
