// The channel sets (--channels; common/image/channel_set.h) on the cpu path and on both GLSL
// variants through EGL (Mesa's llvmpipe in CI): a path's display frame is its full frame's
// colour quantised by the stated rule, exactly (every byte: the colour is computed by the same
// code and only the write differs, so no 1-LSB slack is needed, and none is allowed); its depth
// frame's Z is its full frame's Z bit for bit, so the hit masks are equal; and the channels a
// set lacks are absent, not zeros.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "common/image/frame_channels.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"

namespace isotrace {
namespace {

using glsl::Variant;

Plan small_plan(const std::string& name) {
  Scene s = load_scene((glsl_test::source_root() / ("scenes/poster/" + name + ".toml")).string());
  s.image = {64, 36};
  return make_plan(s);
}

Frame cpu_frame(const Plan& plan, ChannelSet set) {
  CpuRenderOptions o;
  o.threads = 2;
  o.channels = set;
  return CpuPath(o).render(plan, {}).frame;
}

Frame glsl_frame(const Plan& plan, Variant variant, ChannelSet set) {
  GlslPathOptions o;
  o.variant = variant;
  o.backend = gl::Backend::egl;
  o.channels = set;
  return GlslPath(o).render(plan, {}).frame;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// `display` and `depth` against `full`, all three from one path.
void expect_sets_agree(const Frame& full, const Frame& display, const Frame& depth,
                       const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(channel_set_of(full), ChannelSet::full);
  ASSERT_EQ(channel_set_of(display), ChannelSet::display);
  ASSERT_EQ(channel_set_of(depth), ChannelSet::depth);
  EXPECT_TRUE(display.z.empty() && display.nx.empty() && display.steps.empty());
  EXPECT_TRUE(depth.rgba.empty() && depth.nx.empty() && depth.steps.empty());
  ASSERT_EQ(display.rgba.size(), full.rgba.size());
  size_t off = 0, hits = 0;
  for (size_t i = 0; i < full.rgba.size(); ++i)
    off += quantize_unorm8(display.rgba[i]) != quantize_unorm8(full.rgba[i]) ||
           display.rgba[i] != unorm8_value(quantize_unorm8(full.rgba[i]));
  EXPECT_EQ(off, 0u) << "display bytes that are not the full colour quantised";
  ASSERT_EQ(depth.z.size(), full.z.size());
  size_t z_off = 0, mask_off = 0;
  for (size_t k = 0; k < full.z.size(); ++k) {
    z_off += !same_bits(depth.z[k], full.z[k]);
    mask_off += depth.hit(k) != full.hit(k);
    hits += full.hit(k);
  }
  EXPECT_EQ(z_off, 0u) << "depth Z that is not the full Z bit for bit";
  EXPECT_EQ(mask_off, 0u);
  EXPECT_GT(hits, 0u) << "the scene must be in view";
  EXPECT_EQ(display.metadata.at("channels"), "display");
  EXPECT_EQ(depth.metadata.at("channels"), "depth");
}

TEST(ChannelSets, CpuDisplayAndDepthAreTheFullFrameQuantisedAndCut) {
  for (const char* name : {"torus", "three-spheres"}) {
    const Plan plan = small_plan(name);
    expect_sets_agree(cpu_frame(plan, ChannelSet::full), cpu_frame(plan, ChannelSet::display),
                      cpu_frame(plan, ChannelSet::depth), std::string("cpu ") + name);
  }
}

class ChannelSetsOnLlvmpipe : public ::testing::TestWithParam<Variant> {};

TEST_P(ChannelSetsOnLlvmpipe, DisplayAndDepthAreTheFullFrameQuantisedAndCut) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  for (const char* name : {"torus", "three-spheres"}) {
    const Plan plan = small_plan(name);
    const Frame full = glsl_frame(plan, GetParam(), ChannelSet::full);
    expect_sets_agree(full, glsl_frame(plan, GetParam(), ChannelSet::display),
                      glsl_frame(plan, GetParam(), ChannelSet::depth),
                      std::string(glsl::name_of(GetParam())) + " " + name);
  }
}

// The GLSL program of a smaller set writes one target alone, with the rounding in the shader.
TEST_P(ChannelSetsOnLlvmpipe, TheProgramWritesOnlyTheSetsTarget) {
  const Plan plan = small_plan("torus");
  glsl::EmitOptions o;
  o.channels = ChannelSet::display;
  const std::string display = glsl::emit_checked_shader(plan, GetParam(), o).text();
  EXPECT_TRUE(glsl_test::contains(display, "roundEven(clamp(c, 0.0, 1.0) * 255.0)"));
  EXPECT_FALSE(glsl_test::contains(display, "o_normal_t"));
  EXPECT_FALSE(glsl_test::contains(display, "o_counts"));
  o.channels = ChannelSet::depth;
  const std::string depth = glsl::emit_checked_shader(plan, GetParam(), o).text();
  EXPECT_TRUE(glsl_test::contains(depth, "o_z"));
  EXPECT_FALSE(glsl_test::contains(depth, "o_rgba"));
}

INSTANTIATE_TEST_SUITE_P(BothVariants, ChannelSetsOnLlvmpipe,
                         ::testing::Values(Variant::fragment, Variant::compute),
                         [](const auto& info) {
                           return info.param == Variant::fragment ? std::string("fragment")
                                                                  : std::string("compute");
                         });

}  // namespace
}  // namespace isotrace
