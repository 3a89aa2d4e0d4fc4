include(GoogleTest)

# The sanitizer build (ISOTRACE_SANITIZE, the `asan` preset) runs every test with these options.
# ASan: leaks checked at exit, uses of a static before its initialiser ran (across files, and
# strictly: no later-initialised file may be touched), and stack use after return (the costly
# one: the cpu suite took 121 s with it against 100 s without, at -O2). LSan: leaks are checked
# against tests/sanitizers/lsan.supp, which names only third-party code (the GL drivers), each
# entry with its reason; a test that used a suppression prints the table of them. UBSan: any
# report fails the test, with its stack, rather than scrolling past in a passing test. Other
# builds set nothing, so their tests run as users run the binaries.
# intercept_tls_get_addr=0: LSan's tracking of dynamic TLS (blocks of dlopen'ed libraries, here
# Mesa's and LLVM's) takes some glibc 2.25+ blocks for glibc 2.19's layout when a block happens
# to start 16 bytes into a page, and its tracer then scans a bogus range and dies ("Tracer caught
# signal 11", google/sanitizers#1322); seen here on llvmpipe tests whose bodies had passed, once a
# shader's text changed. Leaks are still checked; only pointers held in dynamic TLS go unseen.
if(ISOTRACE_SANITIZE)
  set(ISOTRACE_SANITIZER_ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
      "LSAN_OPTIONS=suppressions='${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp'"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# isotrace_add_gtest(NAME LABEL cpu|gpu [OPTIMIZED] SOURCES ... [LIBS ...])
# Every test binary runs from the source tree so tests can read scenes/ and tests/ data.
# A test's own code is compiled at -O0 in every build type: it calls the libraries, which keep
# the build type's optimisation, and at -O3 GoogleTest's expansions cost twice the compile time
# for nothing (a test file: 16 s at -O3, 6.5 s at -O0). OPTIMIZED keeps the build type's level
# for a binary whose own code does the computing (the marching core's templates, instantiated
# in the test).
function(isotrace_add_gtest name)
  cmake_parse_arguments(T "OPTIMIZED" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(NOT T_OPTIMIZED)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ISOTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ISOTRACE_SANITIZE)
    # Sweeps on llvmpipe sample their scenes there (tests/support/scene_files.h).
    target_compile_definitions(${name} PRIVATE ISOTRACE_SANITIZED_BUILD)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS "${T_LABEL}"
    DISCOVERY_TIMEOUT 60)
  if(ISOTRACE_SANITIZE)
    # gtest_discover_tests flattens its PROPERTIES into one list, so an ENVIRONMENT of several
    # variables (itself a list) cannot pass through it. The discovered tests are named, once
    # discovery has run, in the list ${name}_TESTS of the file it writes; this file is read by
    # CTest right after that one (TEST_INCLUDE_FILES keeps its order) and sets the environment.
    set(env_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_sanitizer_environment.cmake")
    file(WRITE "${env_file}"
         "if(${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT\n"
         "    [==[${ISOTRACE_SANITIZER_ENVIRONMENT}]==])\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${env_file}")
  endif()
endfunction()

# One folder per area, each with its own CMakeLists.txt.
file(GLOB ISOTRACE_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area ${ISOTRACE_TEST_AREAS})
  if(IS_DIRECTORY "${area}" AND EXISTS "${area}/CMakeLists.txt")
    add_subdirectory("${area}")
  endif()
endforeach()
