#pragma once
// `ilosa paper`: runs the paper's experiments in simulation and writes DIR/report.md and a
// self-contained DIR/report.html: the tables that correspond to the paper's Tables I–V (this
// run's numbers beside the paper's), the findings checked, the figures, the configurations
// and seeds, the library versions and the run time. Every number is computed by the run.
#include <iosfwd>
#include <string>

#include "report/paper_figures.hpp"
#include "report/paper_suite.hpp"
#include "report/report_document.hpp"

namespace ilosa::report {

struct PaperReportOptions {
  PaperSuiteOptions suite;  ///< suite.out_dir is the report directory
};

struct PaperReportResult {
  PaperSuiteResult suite;
  std::vector<FigureRecord> figures;
  std::string markdown_path, html_path;
  double seconds = 0;  ///< the whole command, experiments and figures
};

/// Builds the document of a finished suite (no file is written); links to run files are
/// relative to `report_dir`.
ReportDocument build_paper_document(const PaperSuiteResult& suite,
                                    const std::vector<FigureRecord>& figures, bool quick,
                                    double total_seconds, const std::string& report_dir);

/// Runs the suite, renders the figures, writes report.md and report.html (atomically).
PaperReportResult write_paper_report(const PaperReportOptions& options);

}  // namespace ilosa::report
