# The docs' links and the code's citations of doc headings (docs/design.md, "Tests"): every
# relative link in README.md and docs/ resolves, every cited heading exists, notes/ is gone and
# the docs speak of the project alone. Python's standard library only.
add_test(NAME docs.links COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES LABELS cpu)
