# The paths that the docs and the code's comments name exist (files move; their mentions must
# follow).
add_test(NAME docs.paths_exist
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_check.py ${PROJECT_SOURCE_DIR})
