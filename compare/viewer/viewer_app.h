// The viewer's state and main loop (run_view's body). The loop sleeps in glfwWaitEvents until
// something happens; a frame then draws the panel, applies what changed (uniform-only edits at
// once, new code only once both paths have built it), re-renders the paths only when the
// picture changed, and presents.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "compare/viewer/frame_time_history.h"
#include "compare/viewer/imgui_frontend.h"
#include "compare/viewer/presenter.h"
#include "compare/viewer/redraw_policy.h"
#include "compare/viewer/view_model.h"
#include "compare/viewer/view_source.h"
#include "compare/viewer/viewer.h"
#include "compare/viewer/viewer_panel.h"
#include "compare/viewer/viewer_window.h"

namespace isotrace::viewer {

class Viewer {
 public:
  // Opens the window and builds both sides for the scene. Throws isotrace::Error.
  Viewer(Scene scene, const ViewArgs& args);
  ~Viewer();

  // Until the window closes or a screenshot run is done; the exit code.
  int run(std::ostream& out);

 private:
  bool frame();  // true when a screenshot run is done (its picture saved if both sides rendered)
  bool rendered_cleanly() const { return left_error_.empty() && right_error_.empty(); }
  void handle_mouse(const ViewLayout& layout);
  void apply(const PanelActions& actions);
  void try_plan(const std::function<Plan()>& make);
  void type_expression();  // --type-expression: the scripted edit, once
  // After a run's report: throws the scripted edit's refusal, if it had one (exit status 1).
  void refuse_scripted_edit() const;
  void make_right();
  void collect_times();  // the times still held by the sides (GL queries read late)
  PanelInfo panel_info() const;

  // viewer_render.cpp: the pictures, their labels, the difference picture.
  Plan sized_plan(const Plan& plan) const;
  void update_picture_size(const ViewLayout& layout);
  void render_pictures();
  void present(const ViewLayout& layout, int framebuffer_height);
  void draw_labels(const ViewLayout& layout) const;
  void report(std::ostream& out) const;

  ViewArgs args_;
  ViewModel model_;
  // First of the GL owners, so destroyed last: everything below deletes GL objects of its
  // context in its destructor.
  std::unique_ptr<ViewerWindow> window_;
  std::unique_ptr<ImGuiFrontend> ui_;
  std::unique_ptr<Presenter> presenter_;
  PictureTexture difference_texture_;
  std::unique_ptr<ViewSource> left_, right_;
  std::string right_note_;
  FrameTimeHistory left_times_, right_times_;
  PanelControls controls_;
  RedrawPolicy policy_;
  std::string build_error_, left_error_, right_error_;
  // --type-expression's refusal as the panel shows it (the expression, a caret at the column).
  std::string scripted_refusal_;
  std::optional<FrameDiff> figures_;
  int picture_width_ = 0, picture_height_ = 0;
};

}  // namespace isotrace::viewer
