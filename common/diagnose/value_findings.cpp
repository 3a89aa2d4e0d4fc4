// Static findings on values: what the rendering paths, which compute in float, would see.
#include <cmath>
#include <limits>
#include <sstream>

#include "common/cpu/expr_surfaces.h"
#include "common/diagnose/findings.h"

namespace isotrace {
namespace {

// Points per axis of the grid over a surface's bounds. 16^3 = 4096 points: about 2 ms for a
// surface of a few hundred operations, 0.2 s at the node cap, and enough that a surface that
// is finite on any region a ray could resolve is finite at one of them.
constexpr int kGrid = 16;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// The points of a kGrid^3 grid of cell centres over the bounds' box, those inside a sphere
// bound only, and the bounds' centre (a constant f is decided there alone).
std::vector<core::Vec3<float>> grid_points(const Bounds& b) {
  Vec3d lo = b.min, hi = b.max;
  Vec3d centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  if (b.kind == Bounds::Kind::sphere) {
    centre = b.center;
    for (int a = 0; a < 3; ++a) lo[a] = b.center[a] - b.radius, hi[a] = b.center[a] + b.radius;
  }
  std::vector<core::Vec3<float>> out{{float(centre[0]), float(centre[1]), float(centre[2])}};
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j)
      for (int k = 0; k < kGrid; ++k) {
        const int ijk[3] = {i, j, k};
        Vec3d p;
        for (int a = 0; a < 3; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * (ijk[a] + 0.5) / kGrid;
        if (b.kind == Bounds::Kind::sphere) {
          double d2 = 0;
          for (int a = 0; a < 3; ++a) d2 += (p[a] - centre[a]) * (p[a] - centre[a]);
          if (d2 > b.radius * b.radius) continue;
        }
        out.push_back({float(p[0]), float(p[1]), float(p[2])});
      }
  return out;
}

}  // namespace

std::vector<Warning> value_warnings(const Plan& plan) {
  std::vector<Warning> out;
  SourceLocation file;
  file.file = plan.scene_path;
  // A parameter is a float uniform on every path: one beyond float's range is inf there,
  // however finite the scene file's double is.
  for (const Param& p : plan.params)
    if (std::isfinite(p.value) && !std::isfinite(float(p.value)))
      out.push_back({"param-not-float",
                     "the value " + number(p.value) +
                         " is beyond float's range (about 3.4e38): the paths compute in float, "
                         "where it is " +
                         (p.value > 0 ? "inf" : "-inf"),
                     file, "params." + p.name});

  const ExprSurfaces<float> surfaces(plan);
  for (size_t k = 0; k < plan.surfaces.size(); ++k) {
    const Surface& s = plan.surfaces[k].surface;
    if (s.kind != Surface::Kind::implicit) continue;
    size_t nan = 0, inf = 0;
    const std::vector<core::Vec3<float>> points = grid_points(s.bounds);
    for (const core::Vec3<float>& p : points) {
      const float v = surfaces.f(int(k), p);
      if (std::isfinite(v)) break;
      (std::isnan(v) ? nan : inf) += 1;
    }
    if (nan + inf < points.size()) continue;
    const std::string what = inf == 0 ? "NaN" : nan == 0 ? "infinite" : "NaN or infinite";
    out.push_back({"f-not-finite",
                   "f is " + what + " at every one of " + std::to_string(points.size()) +
                       " points spread over its bounds (evaluated in float, as the paths "
                       "evaluate it): the march can find no sign change and the surface will "
                       "not appear",
                   s.f_where, s.name + ".f"});
  }
  return out;
}

std::vector<Warning> plan_warnings(const Plan& plan) {
  std::vector<Warning> out = value_warnings(plan);
  for (Warning& w : march_warnings(plan)) out.push_back(std::move(w));
  return out;
}

}  // namespace isotrace
