#pragma once
// runs.csv: the tidy table of a result directory, one row per run, what a pandas or R user loads
// first (`pd.read_csv("runs.csv")`). Columns, in this order:
//
//   id, group, variant, <every sweep axis, sorted>, seed, status, wall_s, error,
//   <every metric any run recorded, sorted>
//
// A metric a run does not have (not applicable, or a failed run) is an empty cell; text cells
// with a comma, a quote or a line break are quoted as RFC 4180 says.
#include <string>
#include <vector>

#include "experiments/result_files.hpp"

namespace ilosa::experiments {

/// The CSV text of `records` (sorted by id by the caller); write_summary writes it as runs.csv.
std::string runs_csv(const std::vector<RunRecord>& records);

}  // namespace ilosa::experiments
