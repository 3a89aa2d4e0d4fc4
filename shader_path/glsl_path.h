// The `glsl` and `glsl-compute` paths (docs/design.md "Paths"): the scene's generated GLSL marcher
// as a fragment shader over a full-screen triangle (Singh style) or as a compute shader, headless
// through EGL (the NVIDIA GPU, or Mesa's llvmpipe) or OSMesa. Both fill the same Frame as the
// cpu path, and time every frame on the GPU (timestamp queries) and on the host (wall time with
// readback).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "common/codegen/target.h"
#include "common/path.h"
#include "shader_path/gl_context.h"
#include "shader_path/glsl_emitter.h"
#include "shader_path/glsl_renderer.h"

namespace isotrace {

struct GlslPathOptions {
  glsl::Variant variant = glsl::Variant::fragment;
  gl::Backend backend = gl::Backend::automatic;  // --gl auto|egl|osmesa
  bool highlight_invalid = false;                // paint invalid-first rays magenta
  int timer_depth = 8;                           // frames between a query and its read
  glsl::ComputeGroup group{};                    // glsl-compute: --gl-workgroup WxH
  codegen::Specialization specialize = codegen::kDefaultSpecialization;  // --specialize
  int device = -1;  // --device: the GPU by CUDA ordinal (gl_context.h); -1 the first that works
  codegen::Precision precision = codegen::Precision::f32;  // --precision
  ChannelSet channels = ChannelSet::full;                  // --channels
  bool count_samples_only = false;  // steps count the samples alone (Frame's kStepsOfSamples)
};

class GlslPath : public Path {
 public:
  // Opens the GL context at once, so that device() can name the renderer. Throws
  // isotrace::Error with one line saying why when no back end gives GL 4.5 core.
  explicit GlslPath(GlslPathOptions options = {});
  ~GlslPath() override;

  std::string name() const override;    // "glsl" or "glsl-compute"
  std::string device() const override;  // GL_RENDERER, e.g. "NVIDIA H100 80GB HBM3/PCIe/SSE2"
  // GlslRenderer::render in this path's context: the plan's shader generated, validated
  // (glslang) and compiled when it differs from the last one; warm-up frames dropped; frames
  // timed on the GPU back to back, then on the host with readback. Returns the last frame.
  RenderResult render(const Plan& plan, const RenderRequest& request) override;

  const gl::Context& context() const { return *context_; }
  // The source of the program last built (empty before the first render).
  std::string last_shader_source() const;
  // How many programs this path has compiled: under the runtime policy a parameter or camera
  // change leaves it alone.
  int programs_built() const;

 private:
  GlslPathOptions options_;
  std::unique_ptr<gl::Context> context_;
  std::unique_ptr<glsl::GlslRenderer> renderer_;  // GL objects of context_
};

// Why a GLSL path cannot run with this back end here, or nullopt when it can. Opens (and closes)
// a context once per back end and remembers the answer, so later calls are free.
std::optional<std::string> glsl_unavailable_reason(gl::Backend backend, int device = -1);

}  // namespace isotrace
