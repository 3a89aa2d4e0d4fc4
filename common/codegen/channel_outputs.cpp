#include "common/codegen/channel_outputs.h"

namespace isotrace::codegen {
namespace {

// The display set's bytes, R in the lowest: each component clamp(c, 0, 1) * 255, one float
// multiply, rounded to nearest with ties to even (quantize_unorm8 in common/image/
// channel_set.h, the cpu path's rule). No add follows the multiply, so nothing can fuse it;
// rintf and roundEven are the exact roundings (GLSL's round() and packUnorm4x8 leave ties to
// the implementation).
constexpr std::string_view kCudaDisplayBuffers =
    "struct FrameBuffers {\n"
    "  unsigned* rgba8;  // --channels display: RGBA8 a pixel, R in the low byte\n"
    "};\n"
    "static_assert(sizeof(FrameBuffers) == 8, \"host and device disagree on FrameBuffers' "
    "layout\");\n";
constexpr std::string_view kCudaDisplayWrites =
    "  unsigned rgba8 = 0u;\n"
    "  for (int c = 0; c < 4; ++c)\n"
    "    rgba8 |= unsigned(rintf(fminf(fmaxf(float(px.rgba[c]), 0.0f), 1.0f) * 255.0f)) << "
    "(8 * c);\n"
    "  out.rgba8[idx] = rgba8;\n";
constexpr std::string_view kCudaDepthBuffers =
    "struct FrameBuffers {\n"
    "  float* z;  // --channels depth: t of the first hit, +inf where none (the hit mask)\n"
    "};\n"
    "static_assert(sizeof(FrameBuffers) == 8, \"host and device disagree on FrameBuffers' "
    "layout\");\n";
constexpr std::string_view kCudaDepthWrites = "  out.z[idx] = float(px.t);\n";

constexpr std::string_view kGlslPack =
    "uint pack_rgba8(vec4 c) {\n"
    "  uvec4 q = uvec4(roundEven(clamp(c, 0.0, 1.0) * 255.0));\n"
    "  return q.r | (q.g << 8) | (q.b << 16) | (q.a << 24);\n"
    "}\n";

}  // namespace

std::vector<ChannelOutputText> channel_output_texts(ChannelSet channels, Target target) {
  const bool cuda = target == Target::cuda_kernel;
  const bool fragment = target == Target::glsl_fragment;
  switch (channels) {
    case ChannelSet::full:
      return {};
    case ChannelSet::display:
      if (cuda)
        return {{"frame_buffers", std::string(kCudaDisplayBuffers)},
                {"frame_writes", std::string(kCudaDisplayWrites)}};
      return {
          {"frame_outputs",
           std::string(fragment ? "layout(location = 0) out uint o_rgba8;  // --channels display: "
                                  "RGBA8, R in the low byte\n"
                                : "layout(binding = 0, r32ui) uniform writeonly uimage2D o_rgba8;  "
                                  "// --channels display\n") +
               std::string(kGlslPack)},
          {"frame_writes", fragment ? "  o_rgba8 = pack_rgba8(r.rgba);\n"
                                    : "  imageStore(o_rgba8, px, uvec4(pack_rgba8(r.rgba)));\n"}};
    case ChannelSet::depth:
      if (cuda)
        return {{"frame_buffers", std::string(kCudaDepthBuffers)},
                {"frame_writes", std::string(kCudaDepthWrites)}};
      return {{"frame_outputs",
               fragment ? "layout(location = 0) out float o_z;  // --channels depth: t, +inf "
                          "where none\n"
                        : "layout(binding = 0, r32f) uniform writeonly image2D o_z;  // "
                          "--channels depth\n"},
              {"frame_writes",
               fragment ? "  o_z = float(r.t);\n" : "  imageStore(o_z, px, vec4(float(r.t)));\n"}};
  }
  return {};
}

}  // namespace isotrace::codegen
