#pragma once

#include <filesystem>

#include <frenetix/checks/road.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/planner/receding_horizon.hpp>

namespace frenetix::planner {

/// Everything a planning run and its judgement need: the planner file and, from the same folder,
/// route.yaml, checker.yaml and vehicles/ (the layout of configs/).
struct PlanConfig {
    PlannerSetup setup;
    checks::RoadConfig checker_road;
    costs::Tr1Weights tr1;
    std::filesystem::path vehicles;
};

/// Loads it; `threads` > 0 overrides evaluator.threads. Throws ConfigError naming file and key.
[[nodiscard]] PlanConfig load_plan_config(const std::filesystem::path& planner_file, int threads);

}  // namespace frenetix::planner
