// The viewer's pictures: rendering both sides at the size the layout gives them, the
// difference picture, presenting, the labels above the pictures, and the closing report.
#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "compare/report/heatmap.h"
#include "compare/viewer/viewer_app.h"
#include "shader_path/gl_check.h"

namespace isotrace::viewer {
namespace {

bool is_difference(ViewMode mode) {
  return mode == ViewMode::difference || mode == ViewMode::hit_mask;
}

// Renders one side, collecting the times its earlier frames left; an Error goes to `error`.
void render_side(ViewSource& source, const Plan& plan, FrameTimeHistory& times,
                 std::string& error) {
  for (double ms : source.take_times()) times.push(ms);
  try {
    source.render(plan);
    error.clear();
  } catch (const Error& e) {
    error = e.format();
  }
}

void report_side(std::ostream& out, const char* which, const ViewSource& source,
                 const FrameTimeHistory& times) {
  out << which << ": " << source.name() << " on " << source.device() << " (" << source.route()
      << ")";
  const stats::Distribution d = times.summary();
  if (d.n > 0)
    out << ": median " << d.p50 << " ms, std " << d.std << " ms over " << d.n << " frames ("
        << source.clock() << ")";
  out << "\n";
}

}  // namespace

Plan Viewer::sized_plan(const Plan& plan) const {
  Plan sized = plan;
  sized.image.width = std::max(picture_width_, 1);
  sized.image.height = std::max(picture_height_, 1);
  sized.shading.highlight_invalid = controls_.highlight_invalid;
  return sized;
}

void Viewer::update_picture_size(const ViewLayout& layout) {
  // Each picture renders at its rectangle's pixels times the render scale; a difference
  // picture leaves room for the heatmap's legend strip.
  const int legend = is_difference(controls_.mode) ? kLegendHeight : 0;
  const double scale = std::clamp(double(controls_.render_scale), 0.125, 1.0);
  const int w = std::max(int(std::lround(layout.left.w * scale)), 1);
  const int h = std::max(int(std::lround((layout.left.h - legend) * scale)), 1);
  if (w != picture_width_ || h != picture_height_) {
    picture_width_ = w;
    picture_height_ = h;
    policy_.picture_changed();
  }
}

void Viewer::render_pictures() {
  const Plan plan = sized_plan(model_.plan());
  const ViewMode mode = controls_.mode;
  if (mode != ViewMode::right_only) render_side(*left_, plan, left_times_, left_error_);
  if (mode != ViewMode::left_only && right_) render_side(*right_, plan, right_times_, right_error_);
  figures_.reset();
  if (!is_difference(mode) || !right_) return;
  try {
    const DifferencePicture d =
        difference_picture(left_->read_frame(), right_->read_frame(), mode == ViewMode::hit_mask,
                           controls_.difference);
    difference_texture_.upload(d.picture);
    figures_ = d.figures;
  } catch (const Error& e) {
    right_error_ = "difference: " + e.format();
  }
}

void Viewer::present(const ViewLayout& layout, int framebuffer_height) {
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0));
  ISOTRACE_GL(glViewport(0, 0, layout.view.w + layout.panel.w, framebuffer_height));
  ISOTRACE_GL(glClearColor(0.05f, 0.05f, 0.06f, 1.0f));
  ISOTRACE_GL(glClear(GL_COLOR_BUFFER_BIT));
  switch (controls_.mode) {
    case ViewMode::side_by_side:
      presenter_->draw(left_->texture(), layout.left, framebuffer_height, true);
      if (right_) presenter_->draw(right_->texture(), layout.right, framebuffer_height, true);
      break;
    case ViewMode::left_only:
      presenter_->draw(left_->texture(), layout.left, framebuffer_height, true);
      break;
    case ViewMode::right_only:
      if (right_) presenter_->draw(right_->texture(), layout.left, framebuffer_height, true);
      break;
    case ViewMode::difference:
    case ViewMode::hit_mask:
      presenter_->draw(difference_texture_.id(), layout.left, framebuffer_height, false);
      break;
  }
}

void Viewer::draw_labels(const ViewLayout& layout) const {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const auto label = [&](const Rect& r, const std::string& text) {
    draw->PushClipRect(ImVec2(float(r.x), float(r.y)), ImVec2(float(r.x + r.w), float(r.y + r.h)));
    draw->AddText(ImVec2(float(r.x + 6), float(r.y + 3)), IM_COL32(230, 230, 230, 255),
                  text.c_str());
    draw->PopClipRect();
  };
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
  const std::string right_name = right_ ? right_->name() : "(none)";
  std::string left = left_->name(), right = right_name;
  left.append(" (").append(left_->route_tag()).append(")");
  if (right_) right.append(" (").append(right_->route_tag()).append(")");
  std::string text;
  switch (controls_.mode) {
    case ViewMode::side_by_side:
      label(layout.left_label, left);
      label(layout.right_label, right);
      break;
    case ViewMode::left_only:
      label(layout.left_label, left);
      break;
    case ViewMode::right_only:
      label(layout.left_label, right);
      break;
    case ViewMode::difference:
      text.append("|").append(left_->name()).append(" - ").append(right_name).append("| ");
      text.append(name_of(controls_.difference));
      label(layout.left_label, text);
      break;
    case ViewMode::hit_mask:
      text.append("hit mask: orange only ").append(left_->name()).append(", blue only ");
      text.append(right_name);
      label(layout.left_label, text);
      break;
  }
}

void Viewer::report(std::ostream& out) const {
  out << model_.plan().scene_name << " at " << picture_width_ << "x" << picture_height_ << " ("
      << name_of(controls_.mode) << ")\n";
  const gl::Context& gl = window_->context();
  out << "drawn into: " << window_->kind() << ", GL context " << gl.backend() << " (" << gl.device()
      << "), " << gl.renderer() << ", " << gl.version() << "\n";
  for (size_t k : model_.implicit_surfaces()) {
    const Surface& s = model_.plan().surfaces[k].surface;
    out << "  " << s.name << ": f = " << s.f << "\n";
  }
  report_side(out, "left", *left_, left_times_);
  if (right_) report_side(out, "right", *right_, right_times_);
  if (!right_note_.empty()) out << "  " << right_note_ << "\n";
  if (!build_error_.empty())
    out << "build error (the last good plan stays): " << build_error_ << "\n";
  if (!left_error_.empty()) out << "left error: " << left_error_ << "\n";
  if (!right_error_.empty()) out << "right error: " << right_error_ << "\n";
}

}  // namespace isotrace::viewer
