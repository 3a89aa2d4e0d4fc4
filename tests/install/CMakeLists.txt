# Installed like the tools users already have: `cmake --install` into a
# DESTDIR and the .deb from CPack, each run from an unrelated folder.
add_test(NAME install.InstalledBinaryRunsCheckRenderAndCompareFromAnUnrelatedFolder
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh" "${PROJECT_BINARY_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(install.InstalledBinaryRunsCheckRenderAndCompareFromAnUnrelatedFolder
  PROPERTIES LABELS cpu TIMEOUT 300)
if(ISOTRACE_SANITIZE)
  # The sanitizer build's options for the binary this test runs, as for every gtest.
  set_tests_properties(install.InstalledBinaryRunsCheckRenderAndCompareFromAnUnrelatedFolder
    PROPERTIES ENVIRONMENT "${ISOTRACE_SANITIZER_ENVIRONMENT}")
endif()
