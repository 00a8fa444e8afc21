#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "summary_table.hpp"

namespace frenetix::cli {

/// What the batch folders' result.json files (each scenario's JSON line; only those of `rows`)
/// add to the report: the share of cycles decided by each rung of the fallback ladder, and the
/// collisions by kind (a follower driving into the ego from behind, or other). Empty when no
/// folder has a result.json (a batch of an older frenetix).
[[nodiscard]] std::string ladder_report(const std::vector<std::filesystem::path>& dirs,
                                        const std::vector<SummaryRow>& rows);

}  // namespace frenetix::cli
