#pragma once

#include <optional>
#include <string>
#include <vector>

#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/traffic_simulator.hpp>

namespace frenetix::sim {

struct CosimResult {
    planner::ProblemRun run;
    scenario::Solution solution;
    /// The scenario as it happened: lanelets, the planning problem, and every simulated vehicle
    /// as a dynamic obstacle with its executed trajectory (what the checker judges against).
    std::optional<scenario::Scenario> simulated;
    std::vector<double> step_ms;  ///< wall time per step: prediction, planning and the SUMO step
    std::string error;            ///< the simulation's failure, empty when it ran to the end
};

/// Receding-horizon co-simulation of the scenario's (single) planning problem: each step the
/// other vehicles are read from the simulator and predicted (constant velocity / turn rate with
/// the configured inflation), the planner plans and the KS ego executes one step, the ego is
/// moved in the simulator and the simulation advances. Stops at the goal, a collision, the goal's
/// last time step, or a simulation failure (the states executed so far are kept).
[[nodiscard]] CosimResult cosimulate(const scenario::Scenario& scenario, TrafficSimulator& sim,
                                     const planner::PlannerSetup& setup,
                                     const SimulationConfig& config);

}  // namespace frenetix::sim
