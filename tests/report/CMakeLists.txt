ilosa_add_test(report_test
  SOURCES report_document_test.cpp paper_reference_test.cpp learner_plane_test.cpp
    atlas_analysis_test.cpp
  DEPS ilosa::report)

# `ilosa paper --quick` end to end (issue 7: its tables and figure links are checked). Not in
# the sanitizer build: five experiments under ASan take many minutes, and the experiments'
# own short end-to-end runs are instrumented there.
if(NOT ILOSA_SANITIZE)
  add_test(NAME report.paper_quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_quick_check.sh $<TARGET_FILE:ilosa>
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(report.paper_quick PROPERTIES TIMEOUT 300)
endif()
