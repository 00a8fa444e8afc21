#pragma once

#include <string>
#include <utility>
#include <vector>

#include "summary_table.hpp"

namespace frenetix::cli {

/// One configuration's merged summary in a sweep.
struct SweepRun {
    std::string label;  ///< its column name (e.g. the config's name)
    std::vector<SummaryRow> rows;
};

/// Several summaries of the same scenarios side by side: a TSV table (per scenario each run's
/// status and TR1, TR1 only where valid, and the labels of the lowest TR1) and a report (per run
/// the valid count, TR1 mean and median, how often it is best; and the TR1 medians over the
/// scenarios valid in every run, where the runs compare like with like). A scenario absent from a
/// run's summary shows status "-" and is counted. Throws std::invalid_argument for fewer than two
/// runs or a label given twice.
[[nodiscard]] std::pair<std::string, std::string> sweep_table(const std::vector<SweepRun>& runs);

}  // namespace frenetix::cli
