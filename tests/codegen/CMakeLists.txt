# The program description (common/codegen): the data's layouts against the structs and rules
# they stand for, and what the two dialects print from one description. No GL, no NVRTC.
file(GLOB CODEGEN_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
# OPTIMIZED: the tests rewrite and compare generated programs with std::regex, whose templates
# run in the test (13x slower at -O0).
isotrace_add_gtest(isotrace_codegen_tests LABEL cpu OPTIMIZED
  SOURCES ${CODEGEN_TEST_SOURCES}
  LIBS isotrace_codegen)
# The GLSL twin is built with the host compiler at test time (glsl_twin_on_host_test.cpp).
target_link_libraries(isotrace_codegen_tests PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(isotrace_codegen_tests PRIVATE ISOTRACE_HOST_CXX="${CMAKE_CXX_COMPILER}")
