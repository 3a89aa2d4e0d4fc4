// The GLSL of one plan: its program description (common/codegen/program.h) printed by the GLSL
// dialect, for the fragment variant (the `glsl` path) or the compute variant (`glsl-compute`),
// and checked by glslang. What the description holds (the data, read at run time or compiled in;
// the surfaces' functions; the marcher's twin templates) is the same as the CUDA kernel's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/codegen/program.h"
#include "common/error.h"
#include "common/plan.h"
#include "shader_path/glsl_validate.h"

namespace isotrace::glsl {

// `fragment`: the `glsl` path (a fragment shader over a full-screen triangle).
// `compute`: the `glsl-compute` path (the same marcher as a compute shader).
enum class Variant { fragment, compute };

std::string_view name_of(Variant variant);  // the path's name: "glsl", "glsl-compute"
codegen::Target target_of(Variant variant);
Stage stage_of(Variant variant);

// The compute variant's work-group size (its layout line); the dispatch reads it back from the
// linked program. Ignored by the fragment variant.
struct ComputeGroup {
  int x = 8, y = 8;
};
// "WxH" -> a group of at most 1024 invocations, each side >= 1; nullopt otherwise.
std::optional<ComputeGroup> parse_compute_group(std::string_view text);

// How the program is generated beyond the plan.
struct EmitOptions {
  ComputeGroup group;
  codegen::Specialization specialize = codegen::kDefaultSpecialization;
  bool highlight_invalid = false;  // or the plan's own; a value like any other of the scene
  // --precision: double needs fp64 (GL 4.0 core, GL_ARB_gpu_shader_fp64) and refuses, naming
  // them, the functions and the interval tests the twin lacks in double (dialect_glsl.cpp).
  codegen::Precision precision = codegen::Precision::f32;
  // --channels: the targets the program writes (RenderTargets makes the same set's).
  ChannelSet channels = ChannelSet::full;
  // The steps target counts the march's samples alone (codegen::ProgramOptions).
  bool count_samples_only = false;
};

// The description of the plan's program for this variant. Throws isotrace::Error against the
// scene when the plan exceeds the core's limits.
codegen::GpuProgram describe_shader(const Plan& plan, Variant variant,
                                    const EmitOptions& options = {});

// The marcher for `plan`. Throws isotrace::Error against the scene when a surface's code cannot
// be generated (the surface is named, its expression quoted). Does not validate.
codegen::ProgramText emit_shader(const Plan& plan, Variant variant,
                                 const EmitOptions& options = {});

// The vertex stage of the fragment variant: a full-screen triangle from gl_VertexID.
codegen::ProgramText emit_fullscreen_vertex_shader();

// emit_shader, then glslang. A shader glslang rejects becomes an isotrace::Error naming the
// surface whose generated code holds the error (file:line:column of its `f`, key
// "<surface>.f"), its expression, the offending generated line and glslang's message.
codegen::ProgramText emit_checked_shader(const Plan& plan, Variant variant,
                                         const EmitOptions& options = {});

// The Error for a validation failure of `source` (exposed for tests and for driver logs).
Error shader_error(const Plan& plan, const codegen::ProgramText& source, Variant variant,
                   const std::vector<Diagnostic>& errors, std::string_view checker);

}  // namespace isotrace::glsl
