# The paper report (`ilosa paper`): runs the default experiments, regenerates the paper's
# figures from their results and writes report.md / report.html. Also the learner-on-a-plane
# fields that `ilosa field` draws.
ilosa_add_library(report
  SOURCES
    atlas_analysis.cpp
    atlas_figures.cpp
    atlas_report.cpp
    dependency_versions.cpp
    findings.cpp
    learner_plane.cpp
    paper_figures.cpp
    paper_reference.cpp
    paper_report.cpp
    paper_suite.cpp
    report_document.cpp
  PUBLIC_DEPS ilosa::experiments ilosa::viz ilosa::learners ilosa::common Eigen3::Eigen)
