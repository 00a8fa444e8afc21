#pragma once

#include <filesystem>

#include <frenetix/planner/receding_horizon.hpp>

namespace frenetix::test {

struct SumoFixtureOptions {
    double ego_x = 60.0;  ///< ego start on the right lane (y = -1.6), 15 m/s
    double ego_y = -1.6;
    bool traffic = true;  ///< a flow on both lanes; false: one follower behind the ego
    int presimulation_steps = 40;
    int simulation_steps = 200;
    bool corrupt_network = false;  ///< write a malformed .net.xml instead of netconvert's
    int lanes = 2;                 ///< 1: a single lane centred on y = 0 (nowhere to overtake)
    bool ego_in_routes = false;    ///< the route file already has a vehicle called "ego"
};

/// Writes an interactive scenario folder the project makes itself: a straight 500 m two-lane
/// road (SUMO network built with netconvert from plain XML, lanes 3.2 m wide centred on y = 0),
/// traffic routes, the .sumo.cfg, simulation_config.yaml, and the CommonRoad twin
/// ZAM_SumoFixture-1_1_I-1.cr.xml (lanelets on the same lanes, our writer) whose planning problem
/// starts at the option's position and must reach x in [380, 420] by the last step.
/// Returns the folder. Throws std::runtime_error when netconvert fails.
std::filesystem::path write_sumo_fixture(const std::filesystem::path& dir,
                                         const SumoFixtureOptions& options = {});

/// The shipped configs/ (planner.yaml, route.yaml, vehicle 1) as the co-simulation takes them.
planner::PlannerSetup shipped_setup();

}  // namespace frenetix::test
