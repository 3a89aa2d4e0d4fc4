# The comparison harness: `isotrace compare` (report.json, report.md, pictures, the SVG figure),
# `isotrace bench` (the matrix as CSV and JSON, the poster's table), path selection and the
# device notes. Everything renders through the cpu path at toy sizes: seconds on 2 cores.
isotrace_add_gtest(isotrace_compare_tests LABEL cpu
  SOURCES compare_report_test.cpp compare_paths_test.cpp device_notes_test.cpp bench_test.cpp
          staged_folder_test.cpp floor_test.cpp bench_shard_test.cpp bench_baseline_test.cpp
          fake_paths.cpp
  LIBS isotrace_compare nlohmann_json::nlohmann_json)
