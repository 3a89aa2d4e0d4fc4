// The checks behind "no silent empty image" (docs/warnings.md). Two kinds:
//   - static, from the plan alone (plan_warnings): run by `isotrace check` and by every
//     command that renders, before it renders;
//   - after a render, from its frame (frame_warnings): an image with no hit pixel, with the
//     cause found by a probe of a few rays through the cpu marcher.
#pragma once

#include <vector>

#include "common/diagnose/warning.h"
#include "common/image/frame.h"
#include "common/plan.h"

namespace isotrace {

// Parameters beyond float's range, and implicit surfaces whose f is NaN or inf at every point
// of a grid over their bounds, evaluated in float as the rendering paths evaluate it.
std::vector<Warning> value_warnings(const Plan& plan);

// A fixed step that float cannot represent or add to t, or that max_steps steps cannot carry
// across the longest chord of a surface's bounds.
std::vector<Warning> march_warnings(const Plan& plan);

// Both of the above.
std::vector<Warning> plan_warnings(const Plan& plan);

// What a probe of the cpu marcher over a grid of pixels saw, per implicit surface together.
struct ProbeCounts {
  int rays = 0;            // probe rays traced
  int rays_in_bounds = 0;  // rays that met the bounds of an implicit surface
  int rays_cut_short = 0;  // of those, rays whose march stopped at max_steps inside the bounds
  long samples = 0;        // point samples of f taken
  long samples_not_finite = 0;
  int hits = 0;  // rays that hit a surface
};
// `grid` x `grid` pixels spread over the image; each ray is marched as the cpu path does.
ProbeCounts probe_march(const Plan& plan, int grid = 8);

// Nothing when the frame has a hit pixel. Otherwise "empty-image", naming `path`, and the
// causes the probe found (none found: a surface that does not meet the view or has no root in
// its bounds, which the warning says).
std::vector<Warning> frame_warnings(const Plan& plan, const Frame& frame, const std::string& path);

}  // namespace isotrace
