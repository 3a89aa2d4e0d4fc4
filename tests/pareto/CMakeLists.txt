# Speed against error: the reference's error columns in `bench` and `compare`, the reference
# rendered once per (scene, size), and `isotrace pareto` (the front, the figure, its tables).
# Everything renders through the cpu path at toy sizes: seconds on 2 cores.
isotrace_add_gtest(isotrace_pareto_tests LABEL cpu
  SOURCES pareto_test.cpp accuracy_columns_test.cpp
          "${PROJECT_SOURCE_DIR}/tests/compare/fake_paths.cpp"
  LIBS isotrace_compare nlohmann_json::nlohmann_json)
