// Per-frame GPU time from a ring of GL timestamp queries (docs/platform-notes.md "GL timing"). Each
// frame is bracketed by two glQueryCounter(GL_TIMESTAMP) calls; a query pair is read only when its
// slot comes round again, `depth` frames later, by which time the GPU has long finished it, so
// timing never stalls the pipeline. Timestamps rather than GL_TIME_ELAPSED because they nest with
// anything.
#pragma once

#include <glad/gl.h>

#include <vector>

namespace isotrace::glsl {

class GpuTimerRing {
 public:
  explicit GpuTimerRing(int depth = 8);  // needs a current GL context
  ~GpuTimerRing();
  GpuTimerRing(const GpuTimerRing&) = delete;
  GpuTimerRing& operator=(const GpuTimerRing&) = delete;

  // Around one frame's GPU work. `keep` false marks a warm-up frame: timed, then dropped.
  void begin(bool keep);
  void end();

  // Reads every query still in flight and returns the kept frames' times in ms, frame order.
  std::vector<double> finish();

 private:
  void collect(int slot);  // reads a slot's pair (waits if the GPU is still on it)

  struct Slot {
    bool busy = false;
    bool keep = false;
    long frame = 0;
  };
  int depth_;
  std::vector<GLuint> queries_;  // 2 per slot: start, end
  std::vector<Slot> slots_;
  std::vector<std::pair<long, double>> times_;  // (frame, ms)
  long frame_ = 0;
};

}  // namespace isotrace::glsl
