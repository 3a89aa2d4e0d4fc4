#include "shader_path/glsl_renderer.h"

#include <algorithm>
#include <chrono>

#include "shader_path/empty_dispatch.h"
#include "shader_path/gl_check.h"
#include "shader_path/gl_program.h"
#include "shader_path/gpu_timer.h"
#include "shader_path/render_targets.h"

namespace isotrace::glsl {

GlslRenderer::GlslRenderer(RendererOptions options, const gl::Context& context)
    : options_(options), context_(context) {
  if (options_.variant == Variant::fragment) ISOTRACE_GL(glCreateVertexArrays(1, &vertex_array_));
}

GlslRenderer::~GlslRenderer() {
  empty_.reset();
  timer_.reset();
  program_.reset();
  targets_.reset();
  if (vertex_array_) glDeleteVertexArrays(1, &vertex_array_);
}

std::string GlslRenderer::name() const {
  return std::string(name_of(options_.variant));
}

namespace {

// GL_ARB_gpu_shader_fp64 (core since GL 4.0, so every GL 4.5 context has it, llvmpipe's too):
// a double program asks for it, and a context that does not list it is refused in words
// rather than with a compile log.
void require_fp64() {
  GLint count = 0;
  ISOTRACE_GL(glGetIntegerv(GL_NUM_EXTENSIONS, &count));
  for (GLint i = 0; i < count; ++i) {
    const auto* name =
        reinterpret_cast<const char*>(ISOTRACE_GL(glGetStringi(GL_EXTENSIONS, GLuint(i))));
    if (name && std::string_view(name) == "GL_ARB_gpu_shader_fp64") return;
  }
  const auto* renderer = reinterpret_cast<const char*>(ISOTRACE_GL(glGetString(GL_RENDERER)));
  throw Error(std::string("--precision double: this GL context (") +
                  (renderer ? renderer : "unknown renderer") +
                  ") lacks GL_ARB_gpu_shader_fp64, so GLSL has no double; the cpu and cuda paths "
                  "march in double",
              {}, "--precision");
}

}  // namespace

codegen::GpuProgram GlslRenderer::prepare(const Plan& plan) {
  if (options_.emit.precision == codegen::Precision::f64 && !fp64_checked_) {
    require_fp64();
    fp64_checked_ = true;
  }
  EmitOptions emit = options_.emit;
  emit.highlight_invalid = emit.highlight_invalid || plan.shading.highlight_invalid;
  codegen::GpuProgram description = describe_shader(plan, options_.variant, emit);
  // Printing is cheap; validating and compiling are not, so they run only for new text.
  codegen::ProgramText text = codegen::print_program(description);
  if (!program_ || text.text() != source_) {
    std::string fresh = text.text();
    auto program = std::make_unique<GlProgram>(plan, options_.variant, std::move(text));  // throws
    program_ = std::move(program);
    source_ = std::move(fresh);
    ++programs_built_;
  }
  ensure_targets(plan.image.width, plan.image.height);
  return description;
}

void GlslRenderer::ensure_targets(int width, int height) {
  if (targets_ && targets_->width() == width && targets_->height() == height &&
      targets_->channels() == options_.emit.channels)
    return;
  targets_.reset();
  targets_ = std::make_unique<RenderTargets>(width, height, options_.emit.channels);
}

ComputeGroup GlslRenderer::work_group() const {
  return program_ ? program_->work_group() : ComputeGroup{1, 1};
}

void GlslRenderer::bind(const codegen::GpuProgram& program) {
  program_->bind_data(program);
  ISOTRACE_GL(glUseProgram(program_->id()));
  if (options_.variant == Variant::fragment) {
    targets_->bind_for_draw();
    ISOTRACE_GL(glBindVertexArray(vertex_array_));
    ISOTRACE_GL(glDisable(GL_DEPTH_TEST));
    ISOTRACE_GL(glDisable(GL_BLEND));
    ISOTRACE_GL(glDisable(GL_SCISSOR_TEST));
  } else {
    targets_->bind_as_images();
  }
}

void GlslRenderer::issue_frame() {
  if (options_.variant == Variant::fragment) {
    ISOTRACE_GL(glDrawArrays(GL_TRIANGLES, 0, 3));
    return;
  }
  const ComputeGroup g = program_->work_group();
  ISOTRACE_GL(glDispatchCompute(GLuint((targets_->width() + g.x - 1) / g.x),
                                GLuint((targets_->height() + g.y - 1) / g.y), 1));
}

void GlslRenderer::draw(const Plan& plan) {
  const codegen::GpuProgram description = prepare(plan);
  bind(description);
  if (!timer_) timer_ = std::make_unique<GpuTimerRing>(options_.timer_depth);
  timer_->begin(true);
  issue_frame();
  timer_->end();
  // Image stores reach a sampler that presents them only through this barrier.
  if (options_.variant == Variant::compute)
    ISOTRACE_GL(glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT));
  ISOTRACE_GL(glUseProgram(0));
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0));
}

std::vector<double> GlslRenderer::take_times() {
  if (!timer_) return {};
  std::vector<double> times = timer_->finish();
  return times;
}

RenderResult GlslRenderer::render(const Plan& plan, const RenderRequest& request) {
  const codegen::GpuProgram description = prepare(plan);
  bind(description);
  RenderResult result;
  const int frames = std::max(request.frames, 1);
  // Warm-up, dropped: the first frames carry the driver's lazy work (the program's upload, the
  // first touch of the targets) and give the clocks time to rise.
  for (int n = 0; n < std::max(request.warmup, 0); ++n) {
    issue_frame();
    targets_->read_into(result.frame);
  }
  // GPU time: frames issued back to back, as an interactive renderer issues them, so that the
  // GPU neither idles nor drops its clocks between them; the ring reads each query pair
  // timer_depth frames later, so nothing waits for a result.
  GpuTimerRing timer(options_.timer_depth);
  for (int n = 0; n < frames; ++n) {
    timer.begin(true);
    issue_frame();
    timer.end();
  }
  result.times.gpu_ms = timer.finish();
  if (request.overheads) time_overheads(frames, result.times);
  // Wall time, measured apart: one frame delivered to the host, from issue to the end of the
  // readback of every channel. The last one is the frame returned.
  for (int n = 0; n < frames; ++n) {
    const auto start = std::chrono::steady_clock::now();
    issue_frame();
    targets_->read_into(result.frame);
    result.times.wall_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  ISOTRACE_GL(glUseProgram(0));
  ISOTRACE_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0));
  result.frame.metadata = metadata(plan);
  result.frame.metadata["highlight_invalid"] =
      description.scene.highlight_invalid ? "true" : "false";
  if (options_.emit.count_samples_only) result.frame.metadata[kStepsKey] = kStepsOfSamples;
  return result;
}

void GlslRenderer::time_overheads(int frames, FrameTimes& times) {
  // Back to back: the frames between one pair of timestamps, as one slot of a ring.
  GpuTimerRing one(1);
  one.begin(true);
  for (int n = 0; n < frames; ++n) issue_frame();
  one.end();
  const std::vector<double> all = one.finish();
  if (!all.empty()) {
    times.back_to_back_ms = all.front() / frames;
    times.back_to_back_frames = frames;
  }
  // The fragment path's overhead is the raster pipeline's, which an empty compute shader does
  // not measure; it has none here.
  if (options_.variant != Variant::compute) return;
  if (!empty_) empty_ = std::make_unique<EmptyDispatch>(program_->work_group());
  const ComputeGroup g = program_->work_group();
  times.empty_kernel_ms =
      empty_->median_ms(GLuint((targets_->width() + g.x - 1) / g.x),
                        GLuint((targets_->height() + g.y - 1) / g.y), frames, options_.timer_depth);
  // The frame's program again, for the wall-time frames that follow.
  ISOTRACE_GL(glUseProgram(program_->id()));
}

GLuint GlslRenderer::colour_texture() const {
  return targets_ ? targets_->colour_texture() : 0;
}

Frame GlslRenderer::read_frame() {
  Frame frame;
  if (targets_) targets_->read_into(frame);
  return frame;
}

std::map<std::string, std::string> GlslRenderer::metadata(const Plan& plan) const {
  std::map<std::string, std::string> m = plan.options();
  m["path"] = name();
  m["device"] = context_.renderer();
  m["gl.backend"] = context_.backend();
  m["gl.version"] = context_.version();
  m["specialize"] = std::string(codegen::name_of(options_.emit.specialize));
  m["precision"] = std::string(codegen::name_of(options_.emit.precision));
  m["channels"] = std::string(name_of(options_.emit.channels));
  // How the scene reached the shader: std140 as the host packs it, or copied member by member
  // to where the driver reads them (gl_program.cpp, read_block_layout).
  if (program_ && !program_->block_layout().members.empty()) {
    const BlockLayout& b = program_->block_layout();
    m["gl.uniform_block"] = b.identity() ? "std140"
                                         : "driver offsets (" + std::to_string(b.moved) + " of " +
                                               std::to_string(b.members.size()) + " members moved)";
  }
  if (options_.variant == Variant::compute) {
    const ComputeGroup g = work_group();
    m["gl.work_group"] = std::to_string(g.x) + "x" + std::to_string(g.y);
  }
  return m;
}

}  // namespace isotrace::glsl
