# How messages write numbers and outside bytes (common/text/): the one formatter and the one
# escaper every message and `isotrace check` use.
isotrace_add_gtest(isotrace_text_tests LABEL cpu
  SOURCES number_text_test.cpp printable_text_test.cpp
  LIBS isotrace_text)
