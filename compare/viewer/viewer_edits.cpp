// What the user changes, applied to the viewer: the mouse's camera moves, the panel's actions,
// and the edits that need new code, which become current only once both paths have built them.
#include <imgui.h>

#include <cmath>

#include "common/error.h"
#include "compare/viewer/orbit_camera.h"
#include "compare/viewer/viewer_app.h"

namespace isotrace::viewer {

void Viewer::handle_mouse(const ViewLayout& layout) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  const MouseMapping mapping;
  Camera camera = model_.plan().camera;
  bool moved = false;
  const auto dragging = [&](ImGuiMouseButton b) {
    return ImGui::IsMouseDragging(b, 0.0f) &&
           layout.view.contains(io.MouseClickedPos[b].x, io.MouseClickedPos[b].y);
  };
  const double dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  if (dx != 0.0 || dy != 0.0) {
    const bool panning = dragging(ImGuiMouseButton_Right) || dragging(ImGuiMouseButton_Middle) ||
                         (dragging(ImGuiMouseButton_Left) && io.KeyShift);
    if (panning) {
      const double h = std::max(layout.left.h, 1);
      camera = pan(camera, dx / h, -dy / h);  // screen y runs down, the view's up runs up
      moved = true;
    } else if (dragging(ImGuiMouseButton_Left)) {
      camera =
          orbit(camera, dx * mapping.orbit_radians_per_pixel, dy * mapping.orbit_radians_per_pixel);
      moved = true;
    }
  }
  if (io.MouseWheel != 0.0f && layout.view.contains(io.MousePos.x, io.MousePos.y)) {
    camera = zoom(camera, std::pow(mapping.zoom_per_notch, double(io.MouseWheel)));
    moved = true;
  }
  if (moved) {
    model_.set_camera(camera);
    policy_.picture_changed();
  }
}

void Viewer::apply(const PanelActions& a) {
  if (a.picture_changed) policy_.picture_changed();
  if (a.measure_changed) policy_.set_measuring(controls_.measure);
  for (const auto& [index, value] : a.params_moved) {
    model_.set_param(index, value);  // a uniform: nothing is rebuilt
    policy_.picture_changed();
  }
  if (a.right_changed) {
    try {
      make_right();
    } catch (const Error& e) {
      right_error_ = e.format();
    }
  }
  if (a.march_changed) try_plan([&] { return model_.with_march(controls_.march); });
  if (a.expression_entered) {
    const size_t k = *a.expression_entered;
    try_plan([&] { return model_.with_expression(k, controls_.expressions[k]); });
  }
}

void Viewer::type_expression() {
  const std::vector<size_t> editable = model_.implicit_surfaces();
  if (editable.empty()) {
    build_error_ = "--type-expression: this scene has no expression to edit";
  } else {
    controls_.expressions[editable[0]] = args_.type_expression;
    PanelActions enter;
    enter.expression_entered = editable[0];
    apply(enter);
  }
  args_.type_expression.clear();  // once
  // The scripted edit stands for the user's typing, but no one reads the panel of a screenshot
  // run: its refusal also ends the run in an error, on stderr and in the exit status.
  scripted_refusal_ = build_error_;
}

void Viewer::refuse_scripted_edit() const {
  if (!scripted_refusal_.empty()) throw Error(scripted_refusal_, {}, "--type-expression");
}

void Viewer::try_plan(const std::function<Plan()>& make) {
  try {
    const Plan candidate = sized_plan(make());
    left_->prepare(candidate);
    if (right_) right_->prepare(candidate);
    model_.accept(candidate);
    build_error_.clear();
  } catch (const Error& e) {
    // Both sides go back to the last good plan (a kept program, a loaded module), so the
    // picture stays; the text stays in its field for the user to fix.
    build_error_ = e.format();
    controls_.march = model_.plan().march;
    try {
      left_->prepare(sized_plan(model_.plan()));
      if (right_) right_->prepare(sized_plan(model_.plan()));
    } catch (const Error&) {  // it built before; a failure now shows at the next render
    }
  }
  policy_.picture_changed();
}

}  // namespace isotrace::viewer
