isotrace_add_gtest(isotrace_scene_tests LABEL cpu
  SOURCES bad_scenes_test.cpp scene_files_test.cpp loader_test.cpp key_suggestion_test.cpp
          robustness_test.cpp limits_test.cpp
  LIBS isotrace_scene)
isotrace_add_gtest(isotrace_plan_limits_tests LABEL cpu
  SOURCES plan_limits_test.cpp
  LIBS isotrace_common)
