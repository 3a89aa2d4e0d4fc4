// Static findings on the march: can a fixed step carry the march across a surface's bounds?
// The paths march in float with at most max_steps intervals per surface and ray
// (common/march/march_core.h, step 3), so a step that float rounds to 0, or that t + step
// rounds back to t, or that max_steps times cannot span the bounds, ends every march inside
// the bounds: an empty image, or a surface cut off part way, with nothing else to show for it.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/diagnose/findings.h"

namespace isotrace {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

double length(const Vec3d& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// The centre of the bounds and the radius of a sphere around them (half the box's diagonal).
void enclosing_sphere(const Bounds& b, Vec3d& centre, double& radius) {
  if (b.kind == Bounds::Kind::sphere) {
    centre = b.center;
    radius = b.radius;
    return;
  }
  Vec3d half;
  for (int a = 0; a < 3; ++a) {
    centre[a] = (b.min[a] + b.max[a]) / 2;
    half[a] = (b.max[a] - b.min[a]) / 2;
  }
  radius = length(half);
}

// Whether float's t + step differs from t at this t: below half an ulp of t it does not.
bool advances(float t, float step) {
  return t + step != t;
}

// The scene loader's upper bound on max_steps (common/scene/scene_sections.cpp): a larger
// max_steps is no advice.
constexpr double kMaxStepsCap = 1000000;

}  // namespace

std::vector<Warning> march_warnings(const Plan& plan) {
  std::vector<Warning> out;
  // Only a test that takes the plan's fixed step is judged: lipschitz and amp choose their own.
  if (!traits_of(plan.march.test).fixed_step || !plan.has_implicit()) return out;
  const double step = plan.march.step;
  const float step_f = float(step);
  const SourceLocation file{plan.scene_path, 0, 0};
  if (!(step_f > 0)) {
    out.push_back({"step-not-float",
                   "the step " + number(step) +
                       " is 0 in float (the paths march in float, whose smallest positive "
                       "number is about 1.4e-45): no march can advance",
                   file, "march.step"});
    return out;
  }
  for (const PlannedSurface& ps : plan.surfaces) {
    const Surface& s = ps.surface;
    if (s.kind != Surface::Kind::implicit) continue;
    Vec3d centre;
    double radius = 0;
    enclosing_sphere(s.bounds, centre, radius);
    const double chord = 2 * radius;  // the longest path of a ray through the bounds
    Vec3d to_centre;
    for (int a = 0; a < 3; ++a) to_centre[a] = centre[a] - plan.camera.eye[a];
    const double near = std::max(0.0, length(to_centre) - radius);
    const double far = length(to_centre) + radius;
    if (!advances(float(near), step_f) || !advances(float(far), step_f)) {
      const double t = advances(float(near), step_f) ? far : near;
      out.push_back({"step-below-resolution",
                     "the step " + number(step) + " is below float's resolution at t = " +
                         number(t) + " (half an ulp there is about " + number(t * 6e-8) +
                         "), a distance from the eye at which a ray meets the bounds of " + s.name +
                         ": t + step rounds back to t and the march stops advancing",
                     file, "march.step"});
      continue;
    }
    const double steps_needed = chord / step;
    if (steps_needed > plan.march.max_steps)
      out.push_back({"march-cannot-cross",
                     "a march of max_steps = " + std::to_string(plan.march.max_steps) +
                         " steps of " + number(step) + " spans " +
                         number(plan.march.max_steps * step) + ", less than the bounds of " +
                         s.name + " (up to " + number(chord) +
                         " across): rays through their middle stop before leaving them; a "
                         "step of at least " +
                         number(chord / plan.march.max_steps) +
                         (steps_needed <= kMaxStepsCap
                              ? " or max_steps of at least " + number(std::ceil(steps_needed))
                              : std::string()) +
                         " crosses them",
                     file, "march.step"});
  }
  return out;
}

}  // namespace isotrace
