isotrace_add_gtest(isotrace_stats_tests LABEL cpu
  SOURCES percentile_test.cpp distribution_test.cpp bootstrap_test.cpp
  LIBS isotrace_stats)
