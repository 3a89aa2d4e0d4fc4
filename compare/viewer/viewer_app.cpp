#include "compare/viewer/viewer_app.h"

#include <glad/gl.h>

#include "common/error.h"
#include "common/image/png.h"
#include "common/text/printable_text.h"

namespace isotrace::viewer {
namespace {

ViewMode parse_mode(const std::string& name) {
  if (name == "left") return ViewMode::left_only;
  if (name == "right") return ViewMode::right_only;
  if (name == "difference") return ViewMode::difference;
  if (name == "hit-mask") return ViewMode::hit_mask;
  return ViewMode::side_by_side;
}

}  // namespace

Viewer::Viewer(Scene scene, const ViewArgs& args) : args_(args), model_(std::move(scene)) {
  ViewerWindowOptions window;
  window.width = args.width;
  window.height = args.height;
  window.title = "isotrace view: " + model_.plan().scene_name;
  window.offscreen = args.offscreen;
  window.gl_api = args.gl_api;
  window.vsync = args.screenshot.empty();  // a screenshot run measures as fast as it can
  window_ = open_viewer_window(window);
  ui_ = std::make_unique<ImGuiFrontend>(window_->glfw());
  presenter_ = std::make_unique<Presenter>();

  controls_.mode = parse_mode(args.mode);
  controls_.difference =
      args.difference == "depth" ? DifferenceKind::depth : DifferenceKind::colour;
  controls_.right = args.right;
  controls_.render_scale = args.scale;
  controls_.cuda_math = args.path_options.cuda_math;
  controls_.highlight_invalid = args.highlight_invalid;
  controls_.march = model_.plan().march;
  for (const PlannedSurface& s : model_.plan().surfaces)
    controls_.expressions.push_back(s.surface.f);

  left_ = make_glsl_source(glsl::Variant::fragment, window_->context(), args_.path_options);
  make_right();
}

// Members go in reverse order of declaration: every GL owner before the window (viewer_app.h).
Viewer::~Viewer() = default;

void Viewer::make_right() {
  right_.reset();
  PathOptions options = args_.path_options;
  options.cuda_math = controls_.cuda_math;
  RightSource r = make_right_source(controls_.right, window_->context(), options);
  right_ = std::move(r.source);
  right_note_ = r.note;
  right_error_.clear();
  right_times_.clear();
  policy_.picture_changed();
}

int Viewer::run(std::ostream& out) {
  const bool screenshot_run = !args_.screenshot.empty();
  if (screenshot_run) policy_.set_frames_left(std::max(args_.frames, 1));
  while (!window_->should_close()) {
    if (policy_.should_wait()) {
      window_->wait_events();  // idle: sleep until input, a resize or a close request
      policy_.input();
    } else {
      window_->poll_events();
    }
    if (frame()) {
      collect_times();
      report(out);
      if (!rendered_cleanly()) {
        out << "screenshot not written: a side failed to render (above)\n";
        return 1;
      }
      out << "screenshot -> " << printable_text(args_.screenshot) << "\n";
      refuse_scripted_edit();
      return 0;
    }
  }
  collect_times();
  report(out);
  refuse_scripted_edit();
  return 0;
}

void Viewer::collect_times() {
  for (double ms : left_->take_times()) left_times_.push(ms);
  if (right_)
    for (double ms : right_->take_times()) right_times_.push(ms);
}

bool Viewer::frame() {
  // On X11 (GLFW's back end here) and offscreen, window and framebuffer pixels are the same, so
  // one layout serves ImGui, the mouse and GL.
  int width = 0, height = 0;
  window_->framebuffer_size(width, height);
  if (width <= 0 || height <= 0) {  // minimised: nothing to draw until it comes back
    window_->wait_events();
    return false;
  }
  ui_->new_frame(width, height);
  const ViewLayout layout = view_layout(width, height, controls_.mode);
  handle_mouse(layout);
  update_picture_size(layout);
  // The pictures first, then the panel: it shows this frame's times, and what it changes
  // marks the picture for the next frame (drawn at once: the policy sees the change).
  const bool rendered = policy_.should_render();
  if (rendered) {
    render_pictures();
    policy_.rendered();
  }
  apply(draw_panel(layout.panel, model_, controls_, panel_info()));
  if (rendered && !args_.type_expression.empty()) type_expression();
  if (ui_->in_use()) policy_.input();
  // The panel may have switched the mode: lay out what will be shown (a picture the new mode
  // needs follows next frame, which the policy draws at once).
  const ViewLayout shown = view_layout(width, height, controls_.mode);
  draw_labels(shown);
  present(shown, height);
  ui_->render();
  policy_.drew();
  const bool done = !args_.screenshot.empty() && rendered && policy_.frames_left() == 0;
  // A side that failed leaves its picture out: such a window is no screenshot of the two paths.
  if (done && rendered_cleanly()) write_png_rgb8(read_back_buffer(width, height), args_.screenshot);
  window_->swap_buffers();
  return done;
}

PanelInfo Viewer::panel_info() const {
  PanelInfo info;
  info.scene = model_.plan().scene_name + " (" + model_.plan().scene_path + ")";
  info.left = {left_->name(), left_->device(), left_->route(), left_->clock(), "",
               left_error_,   &left_times_};
  if (right_)
    info.right = {right_->name(), right_->device(), right_->route(), right_->clock(),
                  right_note_,    right_error_,     &right_times_};
  else
    info.right.error = right_error_;
  info.right_choices = right_source_choices();
  info.right_choices.insert(info.right_choices.begin(), {"auto", ""});
  info.build_error = build_error_;
  const bool difference =
      controls_.mode == ViewMode::difference || controls_.mode == ViewMode::hit_mask;
  info.figures = difference && figures_ ? &*figures_ : nullptr;
  info.picture_width = picture_width_;
  info.picture_height = picture_height_;
  return info;
}

}  // namespace isotrace::viewer

namespace isotrace {

int run_view(Scene scene, const ViewArgs& args, std::ostream& out) {
  viewer::Viewer viewer(std::move(scene), args);
  return viewer.run(out);
}

}  // namespace isotrace
