# What a reader of the reports sees (issue 15): no GPU figure where the GPU clock does not
# bracket the work, tables under readable names, figure text inside its canvas, report.html
# self-contained; and, where Chromium is installed, the page opened in a real browser.
# Everything renders through the cpu path or fakes at toy sizes: seconds on 2 cores.
isotrace_add_gtest(isotrace_report_tests LABEL cpu
  SOURCES gpu_time_na_test.cpp readable_tables_test.cpp figure_text_test.cpp
          "${PROJECT_SOURCE_DIR}/tests/compare/fake_paths.cpp"
  LIBS isotrace_compare nlohmann_json::nlohmann_json)
