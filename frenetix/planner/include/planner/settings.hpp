#pragma once

#include <filesystem>

#include <planner/evaluator.hpp>

#include <costs/planner_costs.hpp>
#include <sampling/grid.hpp>

namespace frenetix::planner {

/// The `sampling`, `evaluator` and `costs` sections of configs/planner.yaml.
struct PlannerSettings {
    sampling::SamplingConfig sampling;
    EvaluatorConfig evaluator;
    costs::CostWeights costs;
};

/// Throws ConfigError naming the file and key on a missing or unknown key.
[[nodiscard]] PlannerSettings load_planner_settings(const std::filesystem::path& file);

}  // namespace frenetix::planner
