// What a program's entry point writes for a channel set other than `full` (--channels;
// common/image/channel_set.h), in either language: the buffers, targets or images it declares
// and the lines that write them. The entry templates (common/march/cuda/main_kernel.cu,
// common/march/glsl/main_fragment.glsl, main_compute.glsl) hold the full set's between the
// markers `frame_buffers` (CUDA) or `frame_outputs` (GLSL) and `frame_writes`; the printer
// puts these texts in their place. `full` has none, so its programs are what they were before
// channel sets existed, byte for byte (tests/golden/emitted/).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/codegen/target.h"
#include "common/image/channel_set.h"

namespace isotrace::codegen {

struct ChannelOutputText {
  std::string_view splice;  // the template's block it replaces
  std::string text;
};

// Empty for ChannelSet::full.
std::vector<ChannelOutputText> channel_output_texts(ChannelSet channels, Target target);

}  // namespace isotrace::codegen
