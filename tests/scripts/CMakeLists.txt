# The analysis scripts the docs quote figures from (scripts/sass-mix.py, scripts/ncu-table.py: docs/design.md "The
# instruction stream"), on hand-made inputs whose answers are counted by hand. Python's own
# unittest; seconds.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME scripts.SassMixCountsInstructionsFloorOperationsAndLoops
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/sass_mix_test.py"
          "${PROJECT_SOURCE_DIR}/scripts/sass-mix.py")
set_tests_properties(scripts.SassMixCountsInstructionsFloorOperationsAndLoops
  PROPERTIES LABELS cpu TIMEOUT 60)
add_test(NAME scripts.NcuTableReadsNsightComputesRawPage
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/ncu_table_test.py"
          "${PROJECT_SOURCE_DIR}/scripts/ncu-table.py"
          "${CMAKE_CURRENT_SOURCE_DIR}/ncu-torus-fmad-h200.csv")
set_tests_properties(scripts.NcuTableReadsNsightComputesRawPage PROPERTIES LABELS cpu TIMEOUT 60)
