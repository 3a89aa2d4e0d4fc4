// The reference's answer for one ray over a whole plan: the nearest certified first root over
// all surfaces, or none, or uncertain.
//
// Spheres and planes are solved in closed form in double (geometry.h, the same formulas the
// marching core uses). Implicit surfaces are searched by first_root (root_search.h) over their
// bounds, each clipped to [0, nearest answer so far].
//
// Combining surfaces: each implicit search ends in a certified root at t_r, certified nothing,
// or uncertain from t_u on (certified root-free before t_u). The pixel's first root is the
// smallest t_r over all surfaces, and it is certified only if no surface is uncertain before
// it: with t_u < t_r a root of that surface might lie in [t_u, t_r) and be the first. So the
// pixel is uncertain when min t_u < min t_r, and a root otherwise; a doubt beyond the first
// root does not matter.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "common/march/camera.h"
#include "common/march/scene_data.h"
#include "common/plan.h"
#include "common/reference/reference_image.h"
#include "common/reference/root_search.h"

namespace isotrace::reference {

struct ReferenceOptions {
  // Final enclosure width of a root: this times the diameter of the surface's bounds.
  double relative_tolerance = 1e-10;
  // Interval (and point) evaluations one ray may spend over all its surfaces; beyond it the
  // ray is uncertain from where its search had got to.
  std::uint32_t max_evaluations = 100000;
  // Render threads over rows; 0: std::thread::hardware_concurrency().
  int threads = 0;
  // Called on the caller's thread as rows finish (rows done, rows in all), for a progress
  // bar: the reference is the longest part of a report. May be empty.
  std::function<void(size_t rows_done, size_t rows)> progress{};
};

class ReferenceTracer {
 public:
  // The plan must outlive the tracer. Holds interval evaluators with scratch space, so one
  // tracer per thread.
  ReferenceTracer(const Plan& plan, const ReferenceOptions& options = {});
  ~ReferenceTracer();

  const core::SceneData<double>& scene() const { return scene_; }
  // The ray through pixel (i, j), docs/design.md "Camera and pixels", in double.
  core::Ray<double> pixel_ray(int i, int j) const;

  RayRoot trace(const core::Ray<double>& ray);
  RayRoot trace_pixel(int i, int j) { return trace(pixel_ray(i, j)); }

  // Does any surface have a root with t in [t_lo, t_hi] on this ray? root: certainly one;
  // none: certainly not; uncertain: cannot tell. For the accuracy metrics, to ask whether a
  // path's hit is a root at all.
  RootStatus probe(const core::Ray<double>& ray, double t_lo, double t_hi);

 private:
  struct Implicit;

  ReferenceOptions options_;
  core::SceneData<double> scene_;
  std::vector<double> params_;
  std::vector<std::unique_ptr<Implicit>> implicit_;  // by surface index; null if analytic
};

}  // namespace isotrace::reference
