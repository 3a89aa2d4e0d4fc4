# Frame I/O (EXR, PNG, atomic writes) needs only isotrace_image; the diff and heatmap tests
# need the compare library, so they are a binary of their own.
isotrace_add_gtest(isotrace_image_tests LABEL cpu
  SOURCES exr_test.cpp png_test.cpp atomic_file_test.cpp limits_test.cpp
  LIBS isotrace_image)
isotrace_add_gtest(isotrace_diff_tests LABEL cpu
  SOURCES frame_diff_test.cpp heatmap_test.cpp channel_set_test.cpp
  LIBS isotrace_compare)
