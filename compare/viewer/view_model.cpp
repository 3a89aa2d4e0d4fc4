#include "compare/viewer/view_model.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace isotrace::viewer {

ViewModel::ViewModel(Scene scene) : scene_(std::move(scene)), plan_(make_plan(scene_)) {}

void ViewModel::set_param(size_t index, double value) {
  if (index >= plan_.params.size())
    throw Error("no parameter " + std::to_string(index) + " in this scene", {}, "params");
  plan_.params[index].value = value;
}

void ViewModel::set_image(int width, int height) {
  plan_.image.width = std::max(width, 1);
  plan_.image.height = std::max(height, 1);
}

Plan ViewModel::with_expression(size_t index, const std::string& f) const {
  if (index >= plan_.surfaces.size() ||
      plan_.surfaces[index].surface.kind != Surface::Kind::implicit)
    throw Error("surface " + std::to_string(index) + " has no expression to edit", {}, "surface");
  // The scene as it stands now (every expression as last accepted, the current camera and
  // parameter values), with the one expression replaced.
  Scene scene = scene_;
  scene.camera = plan_.camera;
  scene.image = plan_.image;
  scene.params = plan_.params;
  scene.march = plan_.march;
  for (size_t k = 0; k < plan_.surfaces.size(); ++k) scene.surfaces[k] = plan_.surfaces[k].surface;
  Surface& edited = scene.surfaces[index];
  edited.f = f;
  // Typed in the panel, not read from the file: an error points into the text alone.
  edited.f_where = SourceLocation{};
  return make_plan(scene);
}

Plan ViewModel::with_march(const MarchOptions& march) const {
  if (!(march.step > 0) || !(march.tolerance > 0))
    throw Error("step and tolerance must be positive", {}, "march");
  Plan plan = plan_;
  plan.march = march;
  return plan;
}

std::vector<size_t> ViewModel::implicit_surfaces() const {
  std::vector<size_t> out;
  for (size_t k = 0; k < plan_.surfaces.size(); ++k)
    if (plan_.surfaces[k].surface.kind == Surface::Kind::implicit) out.push_back(k);
  return out;
}

SliderRange slider_range(double value) {
  const double s = std::max(std::abs(value), 1.0);
  return {float(value - s), float(value + s)};
}

}  // namespace isotrace::viewer
