// The viewer's Dear ImGui panel: what the view shows, which path is on the right, the march
// options, the scene's parameters as live sliders, the expressions (rebuilt on Enter), and a
// frame-time graph per path with its median and standard deviation. It draws and reports
// what the user changed; the viewer decides what that costs (uniforms, or new code).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/codegen/target.h"
#include "common/scene/scene.h"
#include "compare/harness/frame_diff.h"
#include "compare/viewer/difference_picture.h"
#include "compare/viewer/frame_time_history.h"
#include "compare/viewer/view_layout.h"
#include "compare/viewer/view_model.h"

namespace isotrace::viewer {

// What the user sets; kept between frames.
struct PanelControls {
  ViewMode mode = ViewMode::side_by_side;
  DifferenceKind difference = DifferenceKind::colour;
  std::string right = "auto";  // as asked; the source given may differ (PanelSide::note)
  float render_scale = 1.0f;   // of the window's pixels each picture renders at
  bool measure = false;        // render continuously, for the frame-time graphs
  codegen::CudaMath cuda_math = codegen::CudaMath::fmad;  // cuda: --cuda-math
  bool highlight_invalid = false;
  MarchOptions march;                    // being edited; applied when a control is let go
  std::vector<std::string> expressions;  // edit buffers, one per surface (implicit ones used)
};

// What one side shows, for its line in the panel.
struct PanelSide {
  std::string name, device, route, clock;
  std::string note;   // why this side is not what was asked, if it is not
  std::string error;  // its last render's failure, if any
  const FrameTimeHistory* times = nullptr;
};

struct PanelInfo {
  std::string scene;
  PanelSide left, right;
  std::vector<std::pair<std::string, std::string>> right_choices;  // name, why unavailable
  std::string build_error;             // the last expression or option that did not build
  const FrameDiff* figures = nullptr;  // in the difference modes
  int picture_width = 0, picture_height = 0;
};

// What changed this frame.
struct PanelActions {
  bool picture_changed = false;  // mode, scale, highlight: re-render, no new code
  bool right_changed = false;    // another path on the right, or another cuda math mode
  bool march_changed = false;    // test, refiner, step or tolerance: a new plan
  bool measure_changed = false;
  std::optional<size_t> expression_entered;             // surface whose text was entered
  std::vector<std::pair<size_t, double>> params_moved;  // index, value: uniforms only
};

PanelActions draw_panel(const Rect& rect, const ViewModel& model, PanelControls& controls,
                        const PanelInfo& info);

}  // namespace isotrace::viewer
