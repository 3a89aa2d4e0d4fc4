// Shading: shadow rays cost evaluations only when the scene asks for them, and darken only.
#include <gtest/gtest.h>

#include "common/cpu/cpu_render.h"
#include "common/cpu/cpu_tracer.h"
#include "march_support.h"

namespace isotrace {
namespace {

TEST(Shading, ShadowRaysRunOnlyWhenAskedAndOnlyDarken) {
  Scene scene = test::poster_scene("blobby", 120, 68);
  scene.shading.shadows = false;
  const Plan plain = make_plan(scene);
  scene.shading.shadows = true;
  const Plan shadowed = make_plan(scene);

  const Frame a = render_frame<float>(plain, {});
  const Frame b = render_frame<float>(shadowed, {});
  const CpuTracer<float> tracer(plain);
  long more_evals = 0, darker = 0, brighter = 0, background_off = 0;
  for (int j = 0; j < a.height; ++j) {
    for (int i = 0; i < a.width; ++i) {
      const size_t k = a.index(i, j);
      // Without shadows a pixel costs exactly its primary trace: no shadow work at all.
      unsigned primary = 0;
      tracer.trace_ray(tracer.primary_ray(i, j), core::infinity<float>(), primary);
      ASSERT_EQ(a.steps[k], primary) << "pixel " << i << ", " << j;
      ASSERT_EQ(a.z[k], b.z[k]);
      if (b.steps[k] > a.steps[k]) ++more_evals;
      for (int c = 0; c < 3; ++c) {
        if (b.rgba[4 * k + c] < a.rgba[4 * k + c] - 1e-6f) ++darker;
        if (b.rgba[4 * k + c] > a.rgba[4 * k + c] + 1e-6f) ++brighter;
      }
      if (!a.hit(k))
        for (int c = 0; c < 3; ++c)
          if (a.rgba[4 * k + c] != float(plain.shading.background[c])) ++background_off;
    }
  }
  EXPECT_GT(more_evals, 0);
  EXPECT_GT(darker, 0) << "the blobby's lobes shadow each other";
  EXPECT_EQ(brighter, 0);
  EXPECT_EQ(background_off, 0);
}

}  // namespace
}  // namespace isotrace
