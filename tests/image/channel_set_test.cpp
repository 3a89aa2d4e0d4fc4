// The channel sets' host side (common/image/channel_set.h, frame_channels.h): the display
// rounding rule, a full frame cut to each set, absent channels never compared as zeros, frames
// of two sets refused by the diff, and EXR files of each set read back as that set.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/image/exr.h"
#include "common/image/frame_channels.h"
#include "compare/harness/diff_maps.h"
#include "compare/harness/frame_diff.h"
#include "tests/image/scratch_dir.h"

namespace isotrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Frame full_frame() {
  Frame f(2, 2);
  const float colour[16] = {0.0f, 0.25f, 0.5f, 1.0f, 1.5f, -0.5f, 0.999f, 1.0f,
                            0.1f, 0.2f,  0.3f, 1.0f, 0.0f, 0.0f,  0.0f,   1.0f};
  f.rgba.assign(colour, colour + 16);
  f.z = {1.0f, 2.0f, 3.0f, kInf};
  f.steps = {4, 5, 6, 7};
  return f;
}

TEST(ChannelSetRule, RoundsToNearestOfTheClampedValueTimes255) {
  EXPECT_EQ(quantize_unorm8(0.0f), 0);
  EXPECT_EQ(quantize_unorm8(1.0f), 255);
  EXPECT_EQ(quantize_unorm8(-3.0f), 0);
  EXPECT_EQ(quantize_unorm8(7.0f), 255);
  EXPECT_EQ(quantize_unorm8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(quantize_unorm8(0.5f), 128);  // 127.5: the tie goes to the even 128
  EXPECT_EQ(quantize_unorm8(0.25f), 64);  // 63.75
  // Ties to even: 2.5 -> 2 and 3.5 -> 4 (0.5 / 255 is not a float, so the scaled values are
  // given through the multiply's own result).
  EXPECT_EQ(std::nearbyint(2.5f), 2.0f);
  EXPECT_EQ(std::nearbyint(3.5f), 4.0f);
  // Every byte survives the float a display frame holds for it.
  for (int q = 0; q < 256; ++q) EXPECT_EQ(quantize_unorm8(unorm8_value(std::uint8_t(q))), q);
}

TEST(ChannelSetRule, NamesAndBytes) {
  EXPECT_EQ(parse_channel_set("display"), ChannelSet::display);
  EXPECT_FALSE(parse_channel_set("bogus"));
  EXPECT_EQ(channel_set_names(), (std::vector<std::string>{"full", "display", "depth"}));
  EXPECT_EQ(bytes_per_pixel(ChannelSet::full), 48);
  EXPECT_EQ(bytes_per_pixel(ChannelSet::display), 4);
  EXPECT_EQ(bytes_per_pixel(ChannelSet::depth), 4);
}

TEST(ChannelSetFrames, AFullFrameCutToEachSetKeepsThatSetAlone) {
  Frame display = full_frame();
  keep_channel_set(display, ChannelSet::display);
  EXPECT_EQ(channel_set_of(display), ChannelSet::display);
  EXPECT_TRUE(display.z.empty() && display.steps.empty() && display.nx.empty());
  EXPECT_EQ(display.rgba[4], 1.0f);  // 1.5 clamped
  EXPECT_EQ(display.rgba[5], 0.0f);  // -0.5 clamped
  EXPECT_EQ(display.rgba[2], 128 / 255.0f);
  EXPECT_EQ(display.metadata.at("channels"), "display");

  Frame depth = full_frame();
  keep_channel_set(depth, ChannelSet::depth);
  EXPECT_EQ(channel_set_of(depth), ChannelSet::depth);
  EXPECT_TRUE(depth.rgba.empty() && depth.steps.empty());
  EXPECT_EQ(depth.z, full_frame().z);
  EXPECT_FALSE(depth.hit(3));  // +inf: the hit mask needs no channel of its own

  const Frame sized(3, 2, ChannelSet::depth);
  EXPECT_EQ(sized.z.size(), 6u);
  EXPECT_TRUE(sized.rgba.empty());
}

TEST(ChannelSetFrames, ADisplayDiffComparesColourAloneAndDepthDepthAlone) {
  Frame a = full_frame(), b = full_frame();
  b.rgba[0] = 0.5f;  // one colour component off
  b.z[0] = 1.5f;     // and one depth
  keep_channel_set(a, ChannelSet::display);
  keep_channel_set(b, ChannelSet::display);
  const FrameDiff d = diff_frames(a, b);
  EXPECT_EQ(d.channel_set, ChannelSet::display);
  ASSERT_EQ(d.channels.size(), 4u);  // R G B A, no Z: a display frame has none
  EXPECT_EQ(d.channels[0].channel, "R");
  EXPECT_GT(d.rgb_max_abs, 0.4);
  EXPECT_EQ(d.hits_a, 0u) << "no hit mask is counted from absent Z";
  const DiffMaps m = diff_maps(a, b);
  EXPECT_FALSE(m.has_hits);

  Frame c = full_frame(), e = full_frame();
  e.rgba[0] = 0.5f;
  e.z[0] = 1.5f;
  keep_channel_set(c, ChannelSet::depth);
  keep_channel_set(e, ChannelSet::depth);
  const FrameDiff dd = diff_frames(c, e);
  ASSERT_EQ(dd.channels.size(), 1u);
  EXPECT_EQ(dd.channels[0].channel, "Z");
  EXPECT_EQ(dd.channels[0].max_abs, 0.5);
  EXPECT_EQ(dd.rgb_max_abs, 0.0);
  EXPECT_EQ(dd.common_hits, 3u);
}

TEST(ChannelSetFrames, FramesOfTwoSetsAreNotCompared) {
  Frame a = full_frame(), b = full_frame();
  keep_channel_set(b, ChannelSet::depth);
  try {
    diff_frames(a, b);
    FAIL() << "a full frame was diffed against a depth frame";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("different channel sets (full and depth)"), std::string::npos)
        << e.message();
  }
  Frame display = full_frame();
  keep_channel_set(display, ChannelSet::display);
  try {
    require_depth(display, "accuracy");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("accuracy needs Z and the hit mask, which --channels display"),
              std::string::npos)
        << e.message();
  }
}

TEST(ChannelSetFrames, ExrFilesOfEachSetReadBackAsThatSet) {
  testing::ScratchDir scratch("channel-set-exr");
  for (ChannelSet set : {ChannelSet::display, ChannelSet::depth}) {
    Frame f = full_frame();
    keep_channel_set(f, set);
    const std::string path = scratch.file(std::string(name_of(set)) + ".exr");
    write_exr(f, path);
    const Frame back = read_exr(path);
    EXPECT_EQ(channel_set_of(back), set);
    EXPECT_EQ(back.rgba, f.rgba);
    EXPECT_EQ(back.z, f.z);
    EXPECT_EQ(back.metadata.at("channels"), std::string(name_of(set)));
  }
}

}  // namespace
}  // namespace isotrace
