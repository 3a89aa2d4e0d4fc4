# What a reader of the reports sees: no GPU figure where the GPU clock does not
# bracket the work, tables under readable names, figure text inside its canvas, report.html
# self-contained; and, where Chromium is installed, the page opened in a real browser.
# Everything renders through the cpu path or fakes at toy sizes: seconds on 2 cores.
isotrace_add_gtest(isotrace_report_tests LABEL cpu
  SOURCES gpu_time_na_test.cpp readable_tables_test.cpp figure_text_test.cpp html_page_test.cpp summary_output_test.cpp
          markdown_escape_test.cpp csv_cell_test.cpp page_sources_test.cpp
          outside_text_report_test.cpp
          "${PROJECT_SOURCE_DIR}/tests/compare/fake_paths.cpp"
  LIBS isotrace_compare nlohmann_json::nlohmann_json)

# The pages in a real browser. Needs the isotrace executable and, for the check itself,
# Chromium (scripts/packages.txt); skipped, saying so, where Chromium is missing.
add_test(NAME report.HtmlOpensInHeadlessChromiumWithEveryImageAndNoConsoleError
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh" $<TARGET_FILE:isotrace>
          "${CMAKE_CURRENT_BINARY_DIR}/browser"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(report.HtmlOpensInHeadlessChromiumWithEveryImageAndNoConsoleError
  PROPERTIES LABELS cpu SKIP_RETURN_CODE 77 TIMEOUT 300)
if(ISOTRACE_SANITIZE)
  # The sanitizer build's options for the binary this test runs, as for every gtest (LSan's
  # suppressions name the GL drivers' own leaks).
  set_tests_properties(report.HtmlOpensInHeadlessChromiumWithEveryImageAndNoConsoleError
    PROPERTIES ENVIRONMENT "${ISOTRACE_SANITIZER_ENVIRONMENT}")
endif()
