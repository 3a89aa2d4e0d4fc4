# The certified reference: interval arithmetic, the first-root solver, accuracy metrics.

# common/CMakeLists.txt builds one library per common/ folder it names; until it names
# common/interval/ and common/reference/, they are defined here (same layout, same names), and
# once it does these blocks do nothing.
if(NOT TARGET isotrace_interval)
  file(GLOB ISOTRACE_INTERVAL_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/common/interval/*.cpp")
  add_library(isotrace_interval STATIC ${ISOTRACE_INTERVAL_SOURCES})
  target_include_directories(isotrace_interval PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(isotrace_interval PUBLIC isotrace_expr)
endif()
file(GLOB ISOTRACE_REFERENCE_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/common/reference/*.cpp")
if(NOT TARGET isotrace_reference AND ISOTRACE_REFERENCE_SOURCES)
  add_library(isotrace_reference STATIC ${ISOTRACE_REFERENCE_SOURCES})
  target_include_directories(isotrace_reference PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(isotrace_reference PUBLIC isotrace_interval isotrace_common)
endif()

isotrace_add_gtest(interval_test LABEL cpu
  SOURCES interval_ops_test.cpp interval_evaluator_test.cpp
  LIBS isotrace_interval)

isotrace_add_gtest(reference_test LABEL cpu
  SOURCES root_search_test.cpp reference_render_test.cpp
  LIBS isotrace_reference)

# The harness links neither GL nor CUDA, so a cpu-only test can link it whole.
isotrace_add_gtest(accuracy_test LABEL cpu
  SOURCES accuracy_test.cpp
  LIBS isotrace_harness)

isotrace_add_gtest(heavy_scenes_test LABEL cpu
  SOURCES heavy_scenes_test.cpp
  LIBS isotrace_harness)
