#include "common/plan.h"

#include <cmath>
#include <cstdio>

#include "common/expr/ray_polynomial.h"
#include "common/expr/text.h"
#include "common/image/image_limits.h"
#include "common/march/method_names.h"
#include "common/scene/scene_sections.h"
#include "common/text/number_text.h"

namespace isotrace {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string vec3(const Vec3d& v) {
  return expr::cat({"[", number(v[0]), ", ", number(v[1]), ", ", number(v[2]), "]"});
}

// 0 means "keep the scene's"; anything else must be usable. NaN in particular compares false
// with everything, so a test written `> 0` alone would quietly keep the scene's value.
double positive_override(double v, const char* key) {
  if (!(std::isfinite(v) && v > 0))
    throw Error("expected a finite number greater than 0, got " + number_text(v), {}, key);
  return v;
}

}  // namespace

bool Plan::needs_secondary() const {
  if (shading.max_bounces <= 0) return false;
  for (const auto& s : surfaces)
    if (s.surface.material.passes_light_on()) return true;
  return false;
}

bool Plan::has_implicit() const {
  for (const auto& s : surfaces)
    if (s.surface.kind == Surface::Kind::implicit) return true;
  return false;
}

std::vector<std::string> Plan::param_names() const {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  return names;
}

std::vector<float> Plan::param_values() const {
  std::vector<float> values;
  for (const auto& p : params) values.push_back(float(p.value));
  return values;
}

std::map<std::string, std::string> Plan::options() const {
  std::map<std::string, std::string> o;
  o["scene"] = scene_name;
  o["scene.path"] = scene_path;
  o["image.width"] = std::to_string(image.width);
  o["image.height"] = std::to_string(image.height);
  o["camera.eye"] = vec3(camera.eye);
  o["camera.target"] = vec3(camera.target);
  o["camera.up"] = vec3(camera.up);
  o["camera.fov_y"] = number(camera.fov_y);
  o["march.step"] = number(march.step);
  o["march.test"] = std::string(name_of(march.test));
  o["march.refine"] = std::string(name_of(march.refine));
  o["march.tolerance"] = number(march.tolerance);
  o["march.max_refine"] = std::to_string(march.max_refine);
  o["march.max_steps"] = std::to_string(march.max_steps);
  o["march.max_split"] = std::to_string(march.max_split);
  o["march.validity_shrink"] = number(march.validity_shrink);
  o["march.frame"] = std::string(name_of(march.frame));
  o["shading.shadows"] = shading.shadows ? "true" : "false";
  // Named only where the plan uses them, so a plain scene's options (and with them its
  // generated programs and image headers) are what they were before these existed.
  if (needs_extra_rays()) o["image.samples"] = std::to_string(image.samples);
  if (needs_secondary()) {
    o["shading.max_bounces"] = std::to_string(shading.max_bounces);
    o["shading.secondary_bias"] = number(shading.secondary_bias);
  }
  for (const auto& p : params) o["params." + p.name] = number(p.value);
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const Surface& s = surfaces[i].surface;
    const std::string key = "surface[" + std::to_string(i) + "]";
    switch (s.kind) {
      case Surface::Kind::implicit:
        o[key] = "f = " + s.f;
        break;
      case Surface::Kind::sphere:
        o[key] = "sphere center " + vec3(s.center) + " radius " + number(s.radius);
        break;
      case Surface::Kind::plane:
        o[key] = "plane normal " + vec3(s.normal) + " offset " + number(s.offset);
        break;
    }
    if (needs_secondary() && s.material.passes_light_on())
      o[key + ".optics"] = "reflect " + number(s.material.reflect) + " refract " +
                           number(s.material.refract) + " ior " + number(s.material.ior);
  }
  return o;
}

std::string test_refusal(IntervalTest test, const PlannedSurface& s) {
  if (s.surface.kind != Surface::Kind::implicit) return "";
  const expr::SurfaceCode& code = s.code;
  switch (test) {
    case IntervalTest::descartes:
      if (code.ray_degree < 0)
        return "it needs f to be a polynomial in x, y, z of degree at most " +
               std::to_string(expr::kMaxRayDegree) + ", and f has " + code.not_polynomial;
      return "";
    case IntervalTest::lipschitz:
      if (s.surface.lipschitz > 0) return "";
      for (const expr::Instr& in : code.f.code)
        if (in.op == expr::Op::floor || in.op == expr::Op::sign)
          return std::string(
                     "without a stated bound (lipschitz = ... in the surface) it bounds "
                     "the slope by the interval extension of df/dt, which cannot see "
                     "the jumps of ") +
                 std::string(expr::op_info(in.op).name) + " in f";
      return "";
    default:
      return "";
  }
}

namespace {

Error refusal_error(IntervalTest test, const PlannedSurface& s, const std::string& why) {
  return Error("surface '" + s.surface.name + "': the " + std::string(name_of(test)) +
                   " test does not apply: " + why,
               s.surface.f_where, "march.test");
}

}  // namespace

std::optional<Error> test_refusal_error(IntervalTest test, const Plan& plan) {
  for (const PlannedSurface& s : plan.surfaces) {
    const std::string why = test_refusal(test, s);
    if (!why.empty()) return refusal_error(test, s, why);
  }
  return std::nullopt;
}

bool test_applies(IntervalTest test, const Plan& plan) {
  return !test_refusal_error(test, plan);
}

Vec3d local_frame_origin(const Bounds& b) {
  const Vec3d centre = b.kind == Bounds::Kind::box
                           ? Vec3d{0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]),
                                   0.5 * (b.min[2] + b.max[2])}
                           : b.center;
  return {double(float(centre[0])), double(float(centre[1])), double(float(centre[2]))};
}

Plan make_plan(const Scene& scene) {
  if (scene.surfaces.empty())
    throw Error("a scene needs at least one [[surface]]", {scene.path, 0, 0}, "surface");
  if (int(scene.surfaces.size()) > kMaxSurfaces)
    throw Error("at most " + std::to_string(kMaxSurfaces) + " surfaces are supported, got " +
                    std::to_string(scene.surfaces.size()),
                scene.surfaces[kMaxSurfaces].where, "surface");
  if (int(scene.lights.size()) > kMaxLights)
    throw Error("at most " + std::to_string(kMaxLights) + " lights are supported",
                {scene.path, 0, 0}, "light");
  if (int(scene.params.size()) > kMaxParams)
    throw Error("at most " + std::to_string(kMaxParams) + " params are supported",
                {scene.path, 0, 0}, "params");
  check_image_size(scene.image.width, scene.image.height, {scene.path, 0, 0}, "image");

  Plan plan;
  plan.scene_name = scene.name;
  plan.scene_path = scene.path;
  plan.camera = scene.camera;
  plan.image = scene.image;
  plan.march = scene.march;
  plan.shading = scene.shading;
  plan.lights = scene.lights;
  plan.params = scene.params;
  const std::vector<std::string> names = plan.param_names();
  for (const Surface& s : scene.surfaces) {
    PlannedSurface planned{s, {}};
    if (s.kind == Surface::Kind::implicit) {
      if (plan.march.frame == SurfaceFrame::local)
        planned.frame_origin = local_frame_origin(s.bounds);
      try {
        planned.code = expr::compile_surface(s.f, names, s.f_where, planned.frame_origin);
      } catch (const Error& e) {
        // Keep the expression's own location and message; name the surface as the key.
        throw Error(e.message(), e.where(), s.name + ".f");
      }
    }
    const std::string refusal = test_refusal(plan.march.test, planned);
    if (!refusal.empty()) throw refusal_error(plan.march.test, planned, refusal);
    plan.surfaces.push_back(std::move(planned));
  }
  return plan;
}

void apply_overrides(Scene& scene, const Overrides& o) {
  if (o.width > 0 || o.height > 0) {
    // Checked before the scene changes, as the size the render would get.
    const int width = o.width > 0 ? o.width : scene.image.width;
    const int height = o.height > 0 ? o.height : scene.image.height;
    check_image_size(width, height, {}, "--size");
    scene.image.width = width;
    scene.image.height = height;
  }
  if (o.samples != 0) {
    const std::string why = samples_problem(o.samples);
    if (!why.empty()) throw Error(why, {}, "--samples");
    scene.image.samples = o.samples;
  }
  if (o.step != 0) scene.march.step = positive_override(o.step, "--step");
  if (o.tolerance != 0) scene.march.tolerance = positive_override(o.tolerance, "--tolerance");
  if (!o.test.empty()) {
    auto t = parse_interval_test(o.test);
    if (!t)
      throw Error("unknown interval test '" + o.test +
                      "' (expected one of: " + joined(interval_test_names()) + ")",
                  {}, "--test");
    scene.march.test = *t;
  }
  if (!o.frame.empty()) {
    auto f = parse_surface_frame(o.frame);
    if (!f)
      throw Error("unknown frame '" + o.frame +
                      "' (expected one of: " + joined(surface_frame_names()) + ")",
                  {}, "--frame");
    scene.march.frame = *f;
  }
  if (!o.refine.empty()) {
    auto r = parse_refiner(o.refine);
    if (!r)
      throw Error(
          "unknown refiner '" + o.refine + "' (expected one of: " + joined(refiner_names()) + ")",
          {}, "--refine");
    scene.march.refine = *r;
  }
}

}  // namespace isotrace
