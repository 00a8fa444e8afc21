#pragma once

#include <filesystem>
#include <string>

#include <frenetix/planner/plan_config.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::cli {

/// `frenetix plan`'s JSON line for what solve() kept (one object on one line; its members are
/// listed in plan's help). The Python module parses the same line, so both report alike.
[[nodiscard]] std::string plan_json(const scenario::Scenario& s, const planner::Solved& best);

/// Writes what `plan` writes into `dir` (created): solution_<benchmark_id>.xml and
/// <benchmark_id>.svg.
void write_plan_files(const scenario::Scenario& s, const planner::Solved& best,
                      const planner::PlanConfig& cfg, const std::filesystem::path& dir);

}  // namespace frenetix::cli
