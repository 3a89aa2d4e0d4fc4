// An idle viewer sleeps; input, changes, measurements and screenshot runs keep it drawing.
#include <gtest/gtest.h>

#include "compare/viewer/redraw_policy.h"

namespace isotrace::viewer {
namespace {

// Draws frames as the viewer's loop does until the policy would wait; how many it drew.
int frames_until_idle(RedrawPolicy& p, int limit = 100) {
  int n = 0;
  while (!p.should_wait() && n < limit) {
    if (p.should_render()) p.rendered();
    p.drew();
    ++n;
  }
  return n;
}

TEST(RedrawPolicy, AnIdleViewerWaitsForEventsAfterItsFirstFrames) {
  RedrawPolicy p;
  EXPECT_EQ(frames_until_idle(p), RedrawPolicy::kFramesAfterInput);
  EXPECT_TRUE(p.should_wait());
  EXPECT_FALSE(p.should_render());
}

TEST(RedrawPolicy, InputRedrawsThePanelWithoutReRenderingThePaths) {
  RedrawPolicy p;
  frames_until_idle(p);
  p.input();
  EXPECT_FALSE(p.should_wait());
  EXPECT_FALSE(p.should_render());
  EXPECT_EQ(frames_until_idle(p), RedrawPolicy::kFramesAfterInput);
}

TEST(RedrawPolicy, AChangedPictureIsRenderedOnce) {
  RedrawPolicy p;
  frames_until_idle(p);
  p.picture_changed();
  EXPECT_TRUE(p.should_render());
  p.rendered();
  p.drew();
  EXPECT_FALSE(p.should_render());
  EXPECT_TRUE(p.should_wait());
}

TEST(RedrawPolicy, AMeasurementNeverWaitsUntilItStops) {
  RedrawPolicy p;
  p.set_measuring(true);
  EXPECT_EQ(frames_until_idle(p, 50), 50);
  EXPECT_TRUE(p.should_render());
  p.set_measuring(false);
  EXPECT_TRUE(p.should_wait());
}

TEST(RedrawPolicy, AScreenshotRunRendersExactlyItsFrames) {
  RedrawPolicy p;
  frames_until_idle(p);
  p.set_frames_left(5);
  int rendered = 0;
  while (!p.should_wait() && rendered < 100) {
    if (p.should_render()) {
      p.rendered();
      ++rendered;
    }
    p.drew();
  }
  EXPECT_EQ(rendered, 5);
  EXPECT_EQ(p.frames_left(), 0);
}

}  // namespace
}  // namespace isotrace::viewer
