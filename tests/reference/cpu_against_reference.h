// The cpu path (the marcher in float) measured by the certified reference on one plan: what the
// poster's limits are asserted on, for the poster's torus and the heavy scenes alike.
#pragma once

#include "common/cpu/cpu_render.h"
#include "common/reference/reference_render.h"
#include "compare/harness/accuracy.h"

namespace isotrace::test_support {

inline AccuracyReport cpu_against_reference(const Plan& plan) {
  const ReferenceImage ref = render_reference(plan, {1e-10, 100000, 2});
  CpuRenderOptions cpu;
  cpu.threads = 2;
  const Frame frame = render_frame<float>(plan, cpu);
  return measure_accuracy(frame, ref, accuracy_options_for(plan), reference_probe(plan));
}

}  // namespace isotrace::test_support
