# The certified reference: interval arithmetic, the first-root solver, accuracy metrics.

isotrace_add_gtest(interval_test LABEL cpu
  SOURCES interval_ops_test.cpp interval_evaluator_test.cpp
  LIBS isotrace_interval)

# OPTIMIZED: the root search's templates are instantiated and run in the test (8x slower at
# -O0).
isotrace_add_gtest(reference_test LABEL cpu OPTIMIZED
  SOURCES root_search_test.cpp reference_render_test.cpp
  LIBS isotrace_reference)

# The harness links neither GL nor CUDA, so a cpu-only test can link it whole.
isotrace_add_gtest(accuracy_test LABEL cpu
  SOURCES accuracy_test.cpp
  LIBS isotrace_harness)

isotrace_add_gtest(heavy_scenes_test LABEL cpu
  SOURCES heavy_scenes_test.cpp
  LIBS isotrace_harness)
