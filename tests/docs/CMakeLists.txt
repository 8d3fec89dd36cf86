# The paths that the docs and the code's comments name exist (files move; their mentions must
# follow).
add_test(NAME docs.paths_exist
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_check.py ${PROJECT_SOURCE_DIR})
# The code docs/extending.md quotes is verbatim the code of examples/extending/, which the tests
# compile and run.
add_test(NAME docs.extending_examples
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/extending_examples_check.py ${PROJECT_SOURCE_DIR})
