#pragma once

#include <filesystem>

#include <frenetix/checks/road.hpp>
#include <frenetix/costs/planner_costs.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/loop_config.hpp>
#include <frenetix/planner/retry.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/sampling/grid.hpp>

namespace frenetix::planner {

/// The sections of configs/planner.yaml: `vehicle` (whose solution is planned), `sampling`,
/// `evaluator`, `costs` (one cycle), `loop`
/// (receding horizon), `prediction` (obstacles known only by their state), `road` (what the
/// planner treats as drivable) and `retry` (sampling variants for scenarios it failed).
struct PlannerSettings {
    int vehicle_type = 1;  ///< `vehicle.type`: configs/vehicles/vehicle_<type>.yaml
    sampling::SamplingConfig sampling;
    EvaluatorConfig evaluator;
    costs::CostWeights costs;
    LoopConfig loop;
    prediction::PredictionConfig prediction;
    checks::RoadConfig road = checks::RoadConfig::competition();  ///< planner.yaml's rule
    RetryConfig retry;
    friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;
};

/// Throws ConfigError naming the file and key on a missing or unknown key.
[[nodiscard]] PlannerSettings load_planner_settings(const std::filesystem::path& file);
/// The same from a parsed document (e.g. ConfigNode::load_text).
[[nodiscard]] PlannerSettings planner_settings_from(ConfigNode root);

}  // namespace frenetix::planner
