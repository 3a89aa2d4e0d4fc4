# The catalogue of bad inputs (docs/fuzzing.md, "The catalogue"): each case of cases/*.toml is
# one CTest test, catalogue.<file>.<case>, that runs the isotrace binary of this build on the
# input and checks the exit status and the message. Label `catalogue`, not `cpu`: the cases
# test the binary as users run it, so the sanitizer run (-L cpu) leaves them to this build.
find_package(Python3 3.11 COMPONENTS Interpreter REQUIRED)  # tomllib

set(runner "${CMAKE_CURRENT_SOURCE_DIR}/run_case.py")
set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(GLOB case_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cases/*.toml")
foreach(file ${case_files})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  get_filename_component(group "${file}" NAME_WE)
  # The names are read here with a regex rather than a TOML parser: the runner checks, in
  # catalogue.well_formed, that every case has a `name = "..."` line the regex sees.
  file(STRINGS "${file}" lines REGEX "^name = \"[^\"]+\"")
  foreach(line ${lines})
    string(REGEX REPLACE "^name = \"([^\"]+)\".*" "\\1" name "${line}")
    add_test(NAME catalogue.${group}.${name}
             COMMAND Python3::Interpreter "${runner}" --bin "$<TARGET_FILE:isotrace>"
                     --source "${PROJECT_SOURCE_DIR}" --work "${work}" --case "${name}"
                     --cases "${file}")
    set_tests_properties(catalogue.${group}.${name} PROPERTIES
      LABELS catalogue SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endforeach()
add_test(NAME catalogue.well_formed
         COMMAND Python3::Interpreter "${runner}" --source "${PROJECT_SOURCE_DIR}"
                 --cases ${case_files} --check-all 60)
set_tests_properties(catalogue.well_formed PROPERTIES LABELS catalogue)
