// The one GLSL renderer: a plan's program built, fed and run in the GL context current on this
// thread, into RenderTargets. The headless paths (GlslPath, its own EGL or OSMesa context) and
// the viewer (the window's context) both render through it, so warm-up, timing and the
// metadata a frame carries are written once.
#pragma once

#include <glad/gl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/codegen/program.h"
#include "common/path.h"
#include "shader_path/gl_context.h"
#include "shader_path/glsl_emitter.h"

namespace isotrace::glsl {

class GlProgram;
class RenderTargets;
class GpuTimerRing;
class EmptyDispatch;

struct RendererOptions {
  Variant variant = Variant::compute;
  EmitOptions emit;     // work group, specialisation, invalid-root highlight
  int timer_depth = 8;  // frames between a timestamp query and its read
};

class GlslRenderer {
 public:
  // Needs the GL context it will render in to be current; keeps a reference to it.
  GlslRenderer(RendererOptions options, const gl::Context& context);
  ~GlslRenderer();
  GlslRenderer(const GlslRenderer&) = delete;
  GlslRenderer& operator=(const GlslRenderer&) = delete;

  std::string name() const;  // the path: "glsl" or "glsl-compute"

  // Generates the plan's program and, when its text differs from the last one, validates
  // (glslang) and compiles it; whatever was built before stays in use if that throws. Under
  // the runtime policy a camera or parameter change gives the same text: nothing is rebuilt.
  // Returns the program's description, whose data a frame of this plan binds.
  codegen::GpuProgram prepare(const Plan& plan);

  // One frame into the render targets, timed by the renderer's timestamp ring (read later by
  // take_times()); nothing is read back. Prepares first when the plan needs other code.
  void draw(const Plan& plan);
  // The GPU times (ms) of the frames draw() issued since the last call, oldest first.
  std::vector<double> take_times();

  // The headless measurement: request.warmup frames, dropped; request.frames frames back to
  // back, each timed on the GPU by timestamp queries around its draw or dispatch (gpu_ms);
  // request.frames more, each timed on the host from issue to the end of its readback of
  // every channel (wall_ms). Returns the last frame read back, with its metadata.
  RenderResult render(const Plan& plan, const RenderRequest& request);

  // The last frame's colour texture (RGBA32F, texel row 0 the image's top); 0 before a frame.
  GLuint colour_texture() const;
  // The last frame with every channel, read back to the host.
  Frame read_frame();

  const std::string& source() const { return source_; }  // "" before the first prepare
  int programs_built() const { return programs_built_; }
  ComputeGroup work_group() const;  // as the linked program reports it
  // What every frame's metadata says of this renderer: path, device, GL version, back end,
  // specialisation, work group.
  std::map<std::string, std::string> metadata(const Plan& plan) const;

 private:
  // Binds the program, the description's run-time data and the render targets.
  void bind(const codegen::GpuProgram& program);
  void issue_frame();  // one draw or dispatch, with what bind() bound
  void ensure_targets(int width, int height);
  // FrameTimes::back_to_back_ms and empty_kernel_ms (RenderRequest::overheads).
  void time_overheads(int frames, FrameTimes& times);

  RendererOptions options_;
  const gl::Context& context_;
  std::string source_;
  std::unique_ptr<GlProgram> program_;
  std::unique_ptr<RenderTargets> targets_;
  std::unique_ptr<GpuTimerRing> timer_;   // draw()'s frames
  std::unique_ptr<EmptyDispatch> empty_;  // the overhead's empty shader, made on first use
  GLuint vertex_array_ = 0;               // empty: the full-screen triangle comes from gl_VertexID
  int programs_built_ = 0;
  bool fp64_checked_ = false;  // a double program's context has GL_ARB_gpu_shader_fp64
};

}  // namespace isotrace::glsl
