#pragma once
// The paper's figures regenerated from a suite's result directories (models and time series):
// Fig. 2 (unplug fields, one vs three demonstrations), the variance furrows for one and three
// demonstrations, Fig. 4 (push-box field), Fig. 5 (speed against position at contact loss, both
// variants), Fig. 6 (wiping field) and Fig. 7 (field with the overlapping loops after the
// obstacle correction). A figure whose runs are missing (a quick suite drops variants) is
// skipped and listed with the reason.
#include <string>
#include <vector>

#include "report/paper_suite.hpp"

namespace ilosa::report {

struct FigureRecord {
  std::string id;       ///< "fig2-unplug-fields"
  std::string caption;  ///< what it shows, with the runs it came from
  std::string file;  ///< relative to the report directory ("figures/fig2-….png"); empty if skipped
  std::string skipped;  ///< why it was not drawn (empty if drawn)
};

/// Draws every figure into `report_dir`/figures/.
std::vector<FigureRecord> render_paper_figures(const PaperSuiteResult& suite,
                                               const std::string& report_dir);

}  // namespace ilosa::report
