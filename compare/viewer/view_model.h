// The scene as the viewer edits it: the last good Plan, with the camera, parameter values and
// image size changed in place (they reach the paths as uniforms and constants, never as new
// code), and new plans built for the edits that do change code (an expression, the march
// options). A new plan becomes current only once every path has built it, so a typo in the
// panel leaves the last good picture, and its Error, not a blank view.
#pragma once

#include <string>
#include <vector>

#include "common/plan.h"
#include "common/scene/scene.h"

namespace isotrace::viewer {

class ViewModel {
 public:
  // Throws isotrace::Error for a scene make_plan rejects.
  explicit ViewModel(Scene scene);

  const Plan& plan() const { return plan_; }

  // Edits with no new code: each reaches the paths as uniforms (or __constant__ memory).
  void set_camera(const Camera& camera) { plan_.camera = camera; }
  void set_param(size_t index, double value);
  void set_image(int width, int height);

  // The plan with surface `index`'s expression replaced by `f`, everything else as now. Throws
  // isotrace::Error when it does not compile (the message shows `f` with a caret under the
  // column, the key names the surface); the model is unchanged either way.
  Plan with_expression(size_t index, const std::string& f) const;
  // The plan with other march options.
  Plan with_march(const MarchOptions& march) const;
  // Makes `plan` current: call once every path has built it.
  void accept(Plan plan) { plan_ = std::move(plan); }

  // Indices of the surfaces whose expression the panel may edit (the implicit ones).
  std::vector<size_t> implicit_surfaces() const;
  // The scene's parameters as loaded: the sliders' ranges are centred on them.
  const std::vector<Param>& initial_params() const { return scene_.params; }

 private:
  Scene scene_;  // as loaded: lights, shading and analytic surfaces a new plan is built from
  Plan plan_;
};

// A slider's range for a parameter loaded as `value`: [value - s, value + s] with
// s = max(|value|, 1), wide enough to move a radius to zero and back to twice its size.
struct SliderRange {
  float lo = 0, hi = 0;
};
SliderRange slider_range(double value);

}  // namespace isotrace::viewer
