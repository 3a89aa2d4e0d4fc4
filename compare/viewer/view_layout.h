// Where things go in the viewer's window: the panel column on the right, the view area on the
// left, and in it one or two pictures, each under a label strip. The viewer draws by this
// layout and the screenshot test reads the halves by it, so the two cannot drift apart.
#pragma once

#include <string_view>

namespace isotrace::viewer {

// What the view area shows.
enum class ViewMode {
  side_by_side,  // left path | right path, each rendered at half the view's width
  left_only,     // one path over the whole view
  right_only,
  difference,  // |difference| heatmap of the two paths (colour or depth)
  hit_mask,    // where one path hits and the other misses
};

std::string_view name_of(ViewMode mode);

// Window pixels, origin at the top left (as GLFW and ImGui count).
struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  bool contains(double px, double py) const {
    return px >= x && py >= y && px < x + w && py < y + h;
  }
};

inline constexpr int kPanelWidth = 360;  // wide enough for the panel's sliders and graphs
inline constexpr int kLabelHeight = 20;  // one line of ImGui's default font, with margins

struct ViewLayout {
  Rect panel;
  Rect view;                     // everything left of the panel
  Rect left, right;              // the pictures (side by side); `left` alone in the other modes
  Rect left_label, right_label;  // the strips above them that name the paths
  bool two_pictures = false;
};

// The layout of a window of `width` x `height` framebuffer pixels. Never an empty rectangle:
// a tiny window still gets one-pixel pictures rather than negative sizes.
ViewLayout view_layout(int width, int height, ViewMode mode);

}  // namespace isotrace::viewer
