#include "compare/viewer/view_layout.h"

#include <algorithm>

namespace isotrace::viewer {

std::string_view name_of(ViewMode mode) {
  switch (mode) {
    case ViewMode::side_by_side:
      return "side by side";
    case ViewMode::left_only:
      return "left only";
    case ViewMode::right_only:
      return "right only";
    case ViewMode::difference:
      return "|difference|";
    case ViewMode::hit_mask:
      return "hit mask";
  }
  return "?";
}

ViewLayout view_layout(int width, int height, ViewMode mode) {
  width = std::max(width, 2);
  height = std::max(height, kLabelHeight + 1);
  // The panel keeps its width while the window can spare it, and gives way on a narrow one.
  const int panel_w = std::min(kPanelWidth, width / 2);
  ViewLayout l;
  l.panel = {width - panel_w, 0, panel_w, height};
  l.view = {0, 0, width - panel_w, height};
  const int picture_h = height - kLabelHeight;
  l.two_pictures = mode == ViewMode::side_by_side;
  if (l.two_pictures) {
    // Equal widths (an odd column is left dark): both paths render the very same image, so
    // their pictures can be compared pixel by pixel.
    const int left_w = std::max(l.view.w / 2, 1);
    const int right_w = left_w;
    l.left_label = {0, 0, left_w, kLabelHeight};
    l.right_label = {left_w, 0, right_w, kLabelHeight};
    l.left = {0, kLabelHeight, left_w, picture_h};
    l.right = {left_w, kLabelHeight, right_w, picture_h};
  } else {
    l.left_label = {0, 0, l.view.w, kLabelHeight};
    l.left = {0, kLabelHeight, l.view.w, picture_h};
  }
  return l;
}

}  // namespace isotrace::viewer
