#pragma once

#include <filesystem>
#include <string>

#include <frenetix/planner/plan_config.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::cli {

/// What one co-simulation of an interactive folder gave.
struct SimulateOutcome {
    std::string json;   ///< `simulate`'s JSON line (plan's members plus "simulated")
    std::string error;  ///< SUMO's or the simulation's failure; empty when it ran to the end
    bool valid = false;
    scenario::Solution solution;
    std::filesystem::path simulated;  ///< <out>/<id>_simulated.xml
};

/// `frenetix simulate`: co-simulates the folder with SUMO (`port` 0: a free loopback port) and
/// writes into `out` (created) the solution, <id>_simulated.xml, <id>.svg and sumo.log, also
/// when SUMO fails (the states so far). Throws ScenarioError for a malformed folder.
[[nodiscard]] SimulateOutcome simulate_folder(const std::filesystem::path& folder,
                                              const std::filesystem::path& out,
                                              const planner::PlanConfig& cfg, int port, bool gui);

}  // namespace frenetix::cli
