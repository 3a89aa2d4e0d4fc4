include(GoogleTest)

# isotrace_add_gtest(NAME LABEL cpu|gpu SOURCES ... [LIBS ...])
# Every test binary runs from the source tree so tests can read scenes/ and tests/ data.
function(isotrace_add_gtest name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ISOTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS "${T_LABEL}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# One folder per area, each with its own CMakeLists.txt.
file(GLOB ISOTRACE_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area ${ISOTRACE_TEST_AREAS})
  if(IS_DIRECTORY "${area}" AND EXISTS "${area}/CMakeLists.txt")
    add_subdirectory("${area}")
  endif()
endforeach()
