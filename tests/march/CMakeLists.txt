file(GLOB MARCH_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
isotrace_add_gtest(isotrace_march_tests LABEL cpu SOURCES ${MARCH_TEST_SOURCES} LIBS isotrace_common)
