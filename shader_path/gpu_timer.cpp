#include "shader_path/gpu_timer.h"

#include <algorithm>

#include "shader_path/gl_check.h"

namespace isotrace::glsl {

GpuTimerRing::GpuTimerRing(int depth)
    : depth_(std::max(depth, 1)), queries_(size_t(2 * depth_)), slots_(size_t(depth_)) {
  ISOTRACE_GL(glGenQueries(GLsizei(queries_.size()), queries_.data()));
}

GpuTimerRing::~GpuTimerRing() {
  glDeleteQueries(GLsizei(queries_.size()), queries_.data());
}

void GpuTimerRing::begin(bool keep) {
  const int slot = int(frame_ % depth_);
  if (slots_[size_t(slot)].busy) collect(slot);
  slots_[size_t(slot)] = Slot{true, keep, frame_};
  ISOTRACE_GL(glQueryCounter(queries_[size_t(2 * slot)], GL_TIMESTAMP));
}

void GpuTimerRing::end() {
  const int slot = int(frame_ % depth_);
  ISOTRACE_GL(glQueryCounter(queries_[size_t(2 * slot + 1)], GL_TIMESTAMP));
  ++frame_;
}

void GpuTimerRing::collect(int slot) {
  Slot& s = slots_[size_t(slot)];
  if (!s.busy) return;
  GLuint64 start = 0, stop = 0;
  // GL_QUERY_RESULT waits for the result; the ring makes that wait (almost always) empty.
  ISOTRACE_GL(glGetQueryObjectui64v(queries_[size_t(2 * slot)], GL_QUERY_RESULT, &start));
  ISOTRACE_GL(glGetQueryObjectui64v(queries_[size_t(2 * slot + 1)], GL_QUERY_RESULT, &stop));
  if (s.keep) times_.emplace_back(s.frame, double(stop - start) * 1e-6);
  s.busy = false;
}

std::vector<double> GpuTimerRing::finish() {
  for (int slot = 0; slot < depth_; ++slot) collect(slot);
  std::sort(times_.begin(), times_.end());
  std::vector<double> out;
  out.reserve(times_.size());
  for (const auto& [frame, ms] : times_) out.push_back(ms);
  times_.clear();
  return out;
}

}  // namespace isotrace::glsl
