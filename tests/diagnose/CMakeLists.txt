isotrace_add_gtest(isotrace_diagnose_tests LABEL cpu
  SOURCES plan_warnings_test.cpp frame_warnings_test.cpp strict_test.cpp
  LIBS isotrace_compare)
