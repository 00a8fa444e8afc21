#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::sim {

/// The fields of simulation_config.yaml (converted from CommonRoad's simulation_config.p) the
/// co-simulation uses; the file's other fields are left alone.
struct SimulationConfig {
    double dt = 0.1;
    int presimulation_steps = 0;
    int simulation_steps = 0;
    int random_seed = 0;
    double ego_length = 5.0;
    double ego_width = 2.0;
    /// `replay_cr_obstacles` (frenetix's own key, false when absent): the .cr.xml's obstacles are
    /// not SUMO's snapshot but what SUMO does not drive (bicycles, pedestrians, static
    /// obstacles, unplaceable vehicles), replayed as recorded beside SUMO's traffic.
    bool replay_obstacles = false;
    /// `handed_over` (frenetix's own key, empty when absent): replayed obstacles whose recording
    /// the .cr.xml ends where SUMO departs them as vehicles of the same ID. Until SUMO has them
    /// the planner predicts them on past their replay's end at constant velocity, so that they do
    /// not seem to vanish a step before SUMO inserts them.
    std::vector<int> handed_over;
};

/// An interactive scenario folder: `<id>.cr.xml`, `<id>.sumo.cfg` (with its .net.xml and
/// .rou.xml), `simulation_config.yaml`.
struct InteractiveScenario {
    std::filesystem::path folder;
    std::filesystem::path sumo_config;
    scenario::Scenario scenario;
    SimulationConfig config;
};

/// Whether `folder` holds an interactive scenario (a .sumo.cfg and a .cr.xml).
[[nodiscard]] bool is_interactive_folder(const std::filesystem::path& folder);

/// Loads the folder. Throws frenetix::ScenarioError for a bad .cr.xml and std::invalid_argument
/// naming the file for a missing piece or a bad simulation_config.yaml.
[[nodiscard]] InteractiveScenario load_interactive(const std::filesystem::path& folder);

/// The fields of a parsed simulation_config.yaml (`origin` names it in errors). Throws
/// ConfigError for a missing key or a value out of range.
[[nodiscard]] SimulationConfig simulation_config_from(ConfigNode n, const std::string& origin);

}  // namespace frenetix::sim
