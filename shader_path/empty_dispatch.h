// The launch and timing overhead inside every glsl-compute frame time: an empty compute shader
// of the frame's work-group size, dispatched over the same grid between the same pair of
// timestamps a frame is timed with.
#pragma once

#include <glad/gl.h>

#include "shader_path/glsl_emitter.h"

namespace isotrace::glsl {

class EmptyDispatch {
 public:
  // Compiles and links the empty shader in the current context; throws isotrace::Error.
  explicit EmptyDispatch(ComputeGroup group);
  ~EmptyDispatch();
  EmptyDispatch(const EmptyDispatch&) = delete;
  EmptyDispatch& operator=(const EmptyDispatch&) = delete;

  // The median GPU time in ms of `frames` dispatches of groups_x x groups_y work groups.
  // Leaves no program bound.
  double median_ms(GLuint groups_x, GLuint groups_y, int frames, int timer_depth);

 private:
  GLuint program_ = 0;
};

}  // namespace isotrace::glsl
