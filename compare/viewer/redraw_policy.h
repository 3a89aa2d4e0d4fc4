// When the viewer draws, and when it sleeps. It draws after input (for two frames: ImGui shows
// the effect of a click one frame after the event that carried it), re-renders the paths only
// when the picture changed, and draws continuously only while a measurement or a screenshot run
// needs frames. Otherwise the loop blocks in glfwWaitEvents: an idle viewer costs no CPU.
#pragma once

namespace isotrace::viewer {

class RedrawPolicy {
 public:
  // Frames drawn after the last sign of input.
  static constexpr int kFramesAfterInput = 2;

  void input() { ui_frames_ = kFramesAfterInput; }  // an event arrived, or the UI is in use
  void picture_changed() { picture_dirty_ = true; }
  void set_measuring(bool on) { measuring_ = on; }
  // A screenshot run: this many more frames, each re-rendered, then stop.
  void set_frames_left(int frames) { frames_left_ = frames; }

  bool measuring() const { return measuring_; }
  int frames_left() const { return frames_left_; }
  // True: nothing to draw, so block until an event comes.
  bool should_wait() const {
    return ui_frames_ <= 0 && !picture_dirty_ && !measuring_ && frames_left_ <= 0;
  }
  // True: this frame renders the paths (not only the panel over the pictures it has).
  bool should_render() const { return picture_dirty_ || measuring_ || frames_left_ > 0; }

  // After the paths were re-rendered.
  void rendered() {
    picture_dirty_ = false;
    if (frames_left_ > 0) --frames_left_;
  }
  // After each frame drawn.
  void drew() {
    if (ui_frames_ > 0) --ui_frames_;
  }

 private:
  int ui_frames_ = kFramesAfterInput;  // the first frames draw the window at all
  bool picture_dirty_ = true;
  bool measuring_ = false;
  int frames_left_ = 0;
};

}  // namespace isotrace::viewer
