#include "shader_path/empty_dispatch.h"

#include <algorithm>
#include <string>
#include <vector>

#include "common/error.h"
#include "shader_path/gl_check.h"
#include "shader_path/gpu_timer.h"

namespace isotrace::glsl {

EmptyDispatch::EmptyDispatch(ComputeGroup group) {
  const std::string text = "#version 450 core\nlayout(local_size_x = " + std::to_string(group.x) +
                           ", local_size_y = " + std::to_string(group.y) +
                           ") in;\nvoid main() {}\n";
  std::string log;
  const GLuint shader = gl::compile_shader(GL_COMPUTE_SHADER, text.c_str(), log);
  if (!shader) throw Error("the empty compute shader does not compile: " + log, {}, "glsl-compute");
  program_ = gl::link_program({shader}, log);
  if (!program_) throw Error("the empty compute shader does not link: " + log, {}, "glsl-compute");
}

EmptyDispatch::~EmptyDispatch() {
  if (program_) glDeleteProgram(program_);
}

double EmptyDispatch::median_ms(GLuint groups_x, GLuint groups_y, int frames, int timer_depth) {
  ISOTRACE_GL(glUseProgram(program_));
  GpuTimerRing timer(timer_depth);
  for (int n = 0; n < std::max(frames, 1); ++n) {
    timer.begin(true);
    ISOTRACE_GL(glDispatchCompute(groups_x, groups_y, 1));
    timer.end();
  }
  std::vector<double> ms = timer.finish();
  ISOTRACE_GL(glUseProgram(0));
  std::nth_element(ms.begin(), ms.begin() + std::ptrdiff_t(ms.size() / 2), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace isotrace::glsl
