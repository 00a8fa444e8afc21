#pragma once

#include <filesystem>

#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/planner/receding_horizon.hpp>

namespace frenetix::cli {

/// The configuration of `plan`, `render --candidates` and `simulate`: the planner file given by
/// --config (default configs/planner.yaml) and, from the same folder, route.yaml, checker.yaml and
/// vehicles/.
struct PlanConfig {
    planner::PlannerSetup setup;
    checks::RoadConfig checker_road;
    costs::Tr1Weights tr1;
    std::filesystem::path vehicles;
};

/// Loads it; `threads` > 0 overrides evaluator.threads. Throws ConfigError naming file and key.
[[nodiscard]] PlanConfig load_plan_config(const std::filesystem::path& planner_file, int threads);

}  // namespace frenetix::cli
