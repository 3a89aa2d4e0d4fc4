#include "common/device_scene.h"

#include <cmath>
#include <string>

#include "common/scene/scene_sections.h"

namespace isotrace {

static_assert(core::kMaxSurfaces == kMaxSurfaces, "march core and plan disagree on surfaces");
static_assert(core::kMaxLights == kMaxLights, "march core and plan disagree on lights");

namespace {

Vec3d sub(const Vec3d& a, const Vec3d& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3d& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
Vec3d scaled(const Vec3d& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}

template <class R>
core::Vec3<R> vec(const Vec3d& a) {
  return core::Vec3<R>{R(a[0]), R(a[1]), R(a[2])};
}

Vec3d rounded_to_float(const Vec3d& a) {
  return {double(float(a[0])), double(float(a[1])), double(float(a[2]))};
}
double dot(const Vec3d& a, const Vec3d& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The camera basis of docs/design.md "Camera and pixels", computed in double and rounded once
// to float, for every R: the double instantiation (the reference) shoots the very rays the
// float paths shoot, which matters once the camera is far (1e5 away, a ulp of the basis
// moves the ray by 1e-2 at the object).
template <class R>
core::CameraData<R> camera_data(const Plan& plan) {
  const Camera& c = plan.camera;
  const Vec3d view = sub(c.target, c.eye);
  if (!(norm(view) > 0.0))
    throw Error("camera eye and target coincide", {plan.scene_path, 0, 0}, "camera.target");
  const Vec3d forward = scaled(view, 1.0 / norm(view));
  const Vec3d side = cross(forward, c.up);
  if (!(norm(side) > 0.0))
    throw Error("camera up is parallel to the view direction", {plan.scene_path, 0, 0},
                "camera.up");
  const Vec3d right = scaled(side, 1.0 / norm(side));
  const Vec3d up = cross(right, forward);
  const double pi = 3.14159265358979323846;
  return core::CameraData<R>{vec<R>(rounded_to_float(c.eye)), vec<R>(rounded_to_float(forward)),
                             vec<R>(rounded_to_float(right)), vec<R>(rounded_to_float(up)),
                             R(float(std::tan(0.5 * c.fov_y * pi / 180.0)))};
}

// The primary rays' origin in the surface's frame (scene_data.h, SurfaceData::view_origin),
// from the camera as the paths hold it (rounded to float), in double.
template <class R>
void set_view(const Plan& plan, const PlannedSurface& planned, core::SurfaceData<R>& d) {
  const core::CameraData<double> cam = camera_data<double>(plan);
  const Vec3d eye{cam.eye.x, cam.eye.y, cam.eye.z};
  const Vec3d forward{cam.forward.x, cam.forward.y, cam.forward.z};
  d.frame_origin = vec<R>(planned.frame_origin);
  if (plan.march.frame == SurfaceFrame::global) {
    d.view_origin = vec<R>(eye);
    d.view_t = R(0);
    return;
  }
  // Rounded to float first, so that view_origin is computed for the view_t a float kernel
  // reads: the two then describe the same ray exactly.
  const double view_t = double(float(dot(sub(planned.frame_origin, eye), forward)));
  d.view_origin = vec<R>(sub(Vec3d{eye[0] + view_t * forward[0], eye[1] + view_t * forward[1],
                                   eye[2] + view_t * forward[2]},
                             planned.frame_origin));
  d.view_t = R(view_t);
}

template <class R>
core::MaterialData<R> material_data(const Material& m) {
  return core::MaterialData<R>{vec<R>(m.color), R(m.diffuse), R(m.specular), R(m.shininess)};
}

template <class R>
core::SurfaceData<R> surface_data(const Plan& plan, const PlannedSurface& planned) {
  const Surface& s = planned.surface;
  core::SurfaceData<R> d{};
  d.material = material_data<R>(s.material);
  switch (s.kind) {
    case Surface::Kind::implicit:
      d.kind = core::kSurfaceImplicit;
      d.bounds_kind = s.bounds.kind == Bounds::Kind::box ? core::kBoundsBox : core::kBoundsSphere;
      d.bounds_center = vec<R>(s.bounds.center);
      d.bounds_radius = R(s.bounds.radius);
      d.box_min = vec<R>(s.bounds.min);
      d.box_max = vec<R>(s.bounds.max);
      d.lipschitz = R(s.lipschitz);
      set_view(plan, planned, d);
      break;
    case Surface::Kind::sphere:
      d.kind = core::kSurfaceSphere;
      d.center = vec<R>(s.center);
      d.radius = R(s.radius);
      break;
    case Surface::Kind::plane: {
      // The core wants a unit normal (it is the shading normal too); scaling the offset by the
      // same factor keeps the plane where the file put it.
      const double len = norm(s.normal);
      if (!(len > 0.0))
        throw Error("plane normal must not be zero",
                    s.where.file.empty() ? SourceLocation{plan.scene_path, 0, 0} : s.where,
                    s.name + ".normal");
      d.kind = core::kSurfacePlane;
      d.normal = vec<R>(scaled(s.normal, 1.0 / len));
      d.offset = R(s.offset / len);
      break;
    }
  }
  return d;
}

}  // namespace

template <class R>
core::SceneData<R> make_scene_data(const Plan& plan, const SceneDataOptions& options) {
  const SourceLocation file{plan.scene_path, 0, 0};
  if (int(plan.surfaces.size()) > core::kMaxSurfaces)
    throw Error("at most " + std::to_string(core::kMaxSurfaces) + " surfaces are supported", file,
                "surface");
  if (int(plan.lights.size()) > core::kMaxLights)
    throw Error("at most " + std::to_string(core::kMaxLights) + " lights are supported", file,
                "light");
  const MarchOptions& m = plan.march;
  if (m.max_split < 0 || m.max_split > core::kMaxSplitDepth)
    throw Error("max_split must lie in [0, " + std::to_string(core::kMaxSplitDepth) + "], got " +
                    std::to_string(m.max_split),
                file, "march.max_split");
  if (plan.image.width <= 0 || plan.image.height <= 0)
    throw Error("image size must be positive", file, "image");

  core::SceneData<R> d{};
  d.camera = camera_data<R>(plan);
  d.width = plan.image.width;
  d.height = plan.image.height;
  // Shadow rays start 100 tolerances off the surface: far enough to clear the root the hit
  // came from (known to within one tolerance) and float noise in f there, near enough not
  // to step over a thin occluder.
  d.march =
      core::MarchData<R>{R(m.step),    R(m.tolerance), R(m.validity_shrink), R(100.0 * m.tolerance),
                         m.max_refine, m.max_steps,    m.max_split};
  d.background = vec<R>(plan.shading.background);
  d.ambient = R(plan.shading.ambient);
  d.shadows = plan.needs_shadows() ? 1 : 0;
  d.highlight_invalid = plan.shading.highlight_invalid || options.highlight_invalid ? 1 : 0;
  d.light_count = int(plan.lights.size());
  for (int i = 0; i < d.light_count; ++i)
    d.lights[i] = core::LightData<R>{vec<R>(plan.lights[i].position), vec<R>(plan.lights[i].color)};
  d.surface_count = int(plan.surfaces.size());
  for (int k = 0; k < d.surface_count; ++k) d.surfaces[k] = surface_data<R>(plan, plan.surfaces[k]);
  return d;
}

template core::SceneData<float> make_scene_data<float>(const Plan&, const SceneDataOptions&);
template core::SceneData<double> make_scene_data<double>(const Plan&, const SceneDataOptions&);

template <class R>
core::ExtraRaysData<R> make_extra_rays_data(const Plan& plan) {
  const SourceLocation file{plan.scene_path, 0, 0};
  // The loader and --samples refuse the same; a plan built by hand meets it here.
  if (const std::string why = samples_problem(plan.image.samples); !why.empty())
    throw Error(why, file, "image.samples");
  int n = 1;
  while (n * n < plan.image.samples) ++n;
  if (plan.shading.max_bounces < 0 || plan.shading.max_bounces > core::kMaxBounces)
    throw Error("max_bounces must lie in [0, " + std::to_string(core::kMaxBounces) + "], got " +
                    std::to_string(plan.shading.max_bounces),
                file, "shading.max_bounces");
  core::ExtraRaysData<R> d{};
  d.samples_per_side = n;
  d.max_bounces = plan.needs_secondary() ? plan.shading.max_bounces : 0;
  d.bias = R(plan.shading.secondary_bias);
  for (size_t k = 0; k < plan.surfaces.size() && k < size_t(core::kMaxSurfaces); ++k) {
    const Material& m = plan.surfaces[k].surface.material;
    d.optics[k] = core::OpticsData<R>{R(m.reflect), R(m.refract), R(m.ior)};
  }
  return d;
}

template core::ExtraRaysData<float> make_extra_rays_data<float>(const Plan&);
template core::ExtraRaysData<double> make_extra_rays_data<double>(const Plan&);

}  // namespace isotrace
