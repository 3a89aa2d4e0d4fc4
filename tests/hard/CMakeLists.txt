# The hard cases of scenes/hard/, one test each: what every interval test and refiner does on
# the case, measured on the cpu path against the certified reference at a small size (the
# whole suite in seconds on 2 cores). compare/accuracy.cpp is compiled in directly, as in
# tests/reference/: it needs only Frame and ReferenceImage, and linking isotrace_compare would
# build every path (GL, CUDA) for a cpu-only test.
file(GLOB HARD_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
isotrace_add_gtest(isotrace_hard_tests LABEL cpu
  SOURCES ${HARD_TEST_SOURCES} "${PROJECT_SOURCE_DIR}/compare/accuracy.cpp"
  LIBS isotrace_reference)
