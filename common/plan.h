// A Plan is what one scene needs, decided once: its surfaces with their compiled expressions,
// the interval test and refiner, the shading features, and the parameters that become
// uniforms. Every path renders from a Plan; none of them reads the scene file.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/expr/surface_code.h"
#include "common/march/method_traits.h"
#include "common/scene/scene.h"
#include "common/scene/scene_limits.h"  // kMaxSurfaces, kMaxLights, kMaxParams

namespace isotrace {

struct PlannedSurface {
  Surface surface;  // as loaded (kind, bounds, sphere/plane data, material, name)
  // Implicit surfaces only; empty programs otherwise. Compiled in the surface's frame: its
  // programs read x, y, z relative to frame_origin (docs/design.md "Local frames").
  expr::SurfaceCode code;
  // The origin of the frame `code` is written in, in scene coordinates: the centre of the
  // bounds rounded to float (so that a float kernel subtracts it exactly) in the local frame,
  // 0 in the global one.
  Vec3d frame_origin{0.0, 0.0, 0.0};
};

// The origin of the local frame of an implicit surface: its bounds' centre, rounded to float.
Vec3d local_frame_origin(const Bounds& bounds);

struct Plan {
  std::string scene_name;
  std::string scene_path;
  Camera camera;
  ImageSize image;
  MarchOptions march;
  Shading shading;
  std::vector<Light> lights;
  std::vector<Param> params;  // index = Instr::index of Op::param
  std::vector<PlannedSurface> surfaces;

  // Only a test or refiner that reads df/dt (taylor, newton) needs the derivative along the
  // ray, and only a test that reads the interval extension (interval) needs f_range: a plan
  // generates nothing else. The march's samples carry df/dt only where the test reads it.
  bool needs_df_dt() const { return samples_df_dt() || refiner_uses_derivative(march.refine); }
  bool samples_df_dt() const { return traits_of(march.test).uses_derivative; }
  bool needs_range() const { return traits_of(march.test).uses_range; }
  bool needs_affine() const { return traits_of(march.test).uses_affine; }
  bool needs_slope_range() const { return traits_of(march.test).uses_slope_range; }
  bool needs_ray_poly() const { return traits_of(march.test).uses_ray_poly; }
  bool needs_shadows() const { return shading.shadows && !lights.empty(); }
  // Reflected or refracted rays: a material passes light on and max_bounces allows a bounce.
  bool needs_secondary() const;
  // More than the one primary ray per pixel: secondary rays or supersampling. A plan without
  // either generates exactly the program it did before these existed (common/codegen/program.h).
  bool needs_extra_rays() const { return needs_secondary() || image.samples > 1; }
  bool has_implicit() const;

  std::vector<std::string> param_names() const;
  std::vector<float> param_values() const;

  // Every option that decides the picture, as text: written into image headers and reports,
  // so a result can be reproduced from its file alone.
  std::map<std::string, std::string> options() const;
};

// Why `test` cannot march the implicit surface `s` ("" when it can): `descartes` needs f to be a
// polynomial in x, y, z of degree at most 12; `lipschitz` without a stated bound needs a slope
// that the interval extension of df/dt bounds, which a jump (floor, sign) does not have.
std::string test_refusal(IntervalTest test, const PlannedSurface& s);
// The error make_plan gives when `test` does not apply to one of the plan's surfaces (file and
// line of its f, its name, the test and why), or nothing when all take it. The plan itself
// may use another test: whether one applies depends only on the compiled surfaces.
std::optional<Error> test_refusal_error(IntervalTest test, const Plan& plan);
bool test_applies(IntervalTest test, const Plan& plan);

// Compiles every implicit surface's expression, and refuses a test that does not apply to one
// of them (test_refusal), naming the surface, the test and why. Expression errors are reported
// against the scene: file, line and column of the offending character inside the `f` string.
Plan make_plan(const Scene& scene);

// Flags from the command line that override [march] and [image].
struct Overrides {
  int width = 0, height = 0;  // 0: keep
  int samples = 0;            // 0: keep
  double step = 0, tolerance = 0;
  std::string test, refine;  // empty: keep
  std::string frame;         // --frame local|global; empty: keep
};
void apply_overrides(Scene& scene, const Overrides& o);

}  // namespace isotrace
