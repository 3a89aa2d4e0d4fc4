// The layout the viewer draws by and the screenshot test reads by.
#include <gtest/gtest.h>

#include "compare/viewer/view_layout.h"

namespace isotrace::viewer {
namespace {

TEST(ViewLayout, SideBySideGivesTwoEqualPicturesLeftOfThePanel) {
  const ViewLayout l = view_layout(1001, 400, ViewMode::side_by_side);
  ASSERT_TRUE(l.two_pictures);
  EXPECT_EQ(l.panel.w, kPanelWidth);
  EXPECT_EQ(l.panel.x + l.panel.w, 1001);
  EXPECT_EQ(l.view.w, 1001 - kPanelWidth);
  // Equal sizes, so the two paths render the very same image and can be compared pixel by pixel.
  EXPECT_EQ(l.left.w, l.right.w);
  EXPECT_EQ(l.left.h, l.right.h);
  EXPECT_EQ(l.right.x, l.left.x + l.left.w);
  EXPECT_LE(l.right.x + l.right.w, l.panel.x);
  EXPECT_EQ(l.left.y, kLabelHeight);
  EXPECT_EQ(l.left.h, 400 - kLabelHeight);
}

TEST(ViewLayout, OtherModesGiveOnePictureOverTheWholeView) {
  for (ViewMode m :
       {ViewMode::left_only, ViewMode::right_only, ViewMode::difference, ViewMode::hit_mask}) {
    const ViewLayout l = view_layout(1200, 500, m);
    EXPECT_FALSE(l.two_pictures) << name_of(m);
    EXPECT_EQ(l.left.w, l.view.w) << name_of(m);
    EXPECT_EQ(l.left.h, 500 - kLabelHeight) << name_of(m);
  }
}

TEST(ViewLayout, ATinyWindowStillGetsPicturesOfAtLeastOnePixel) {
  const ViewLayout l = view_layout(3, 1, ViewMode::side_by_side);
  EXPECT_GE(l.left.w, 1);
  EXPECT_GE(l.left.h, 1);
  EXPECT_GE(l.right.w, 1);
  EXPECT_GE(l.panel.w, 1);
}

TEST(ViewLayout, RectContainsItsTopLeftButNotItsFarEdge) {
  const Rect r{10, 20, 30, 40};
  EXPECT_TRUE(r.contains(10, 20));
  EXPECT_TRUE(r.contains(39.5, 59.5));
  EXPECT_FALSE(r.contains(40, 30));
  EXPECT_FALSE(r.contains(20, 60));
}

}  // namespace
}  // namespace isotrace::viewer
