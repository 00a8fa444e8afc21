#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/sim/map_network.hpp>

namespace frenetix::sim {

/// One vehicle of the random traffic: when it enters, where, and the edges it drives.
struct RandomDeparture {
    std::string id;
    double time = 0.0;  ///< SUMO time, s
    bool truck = false;
    std::vector<std::string> route;  ///< SUMO edges, the first an entry edge
};

/// Seeded traffic on every entry edge of a converted map, as CommonRoad's interactive scenarios
/// have it: Poisson arrivals at the generator templates' density, each vehicle on a random route
/// through the network's connections, presimulated so that the map is filled when the ego
/// enters.
struct RandomTraffic {
    std::uint64_t seed = 0;
    double density_per_km = 0.0;       ///< vehicles per km and lane at the entries
    std::vector<std::string> entries;  ///< edges no connection leads to
    int presimulation_steps = 0;
    std::string vehicle_types;                ///< the templates' "car" and "truck" vTypes, drawn
    std::vector<RandomDeparture> departures;  ///< by time
    std::vector<std::string> cleared;         ///< removed from the ego's entry (write_real_map)
    /// Removed because SUMO drove them into another or teleported them out of a jam in a replay
    /// (write_real_map), by ID in each round.
    std::vector<std::string> crashed;
};

/// Where the ego enters: its centre, heading (rad) and speed at the scenario's first step.
struct EgoEntry {
    Vec2 position{};
    double heading = 0.0, speed = 0.0;
    /// Where it drives: its route's lane centre lines joined (empty: straight on).
    std::vector<Vec2> path{};
    double length = 4.3, width = 1.7;  ///< its body (vehicle type 1, the Ford Escort, rounded up)
};

/// Draws the traffic of network `n` from `seed` over `presimulation + simulation_steps` steps of
/// `dt`: a density within the templates' 8 to 20 vehicles per km and lane, on each entry edge
/// arrivals at lanes x density x 80 % of its speed, one in ten a truck, each route a random
/// walk over the connections that ends where an edge has no successor or would be driven twice
/// (at most 40 edges). The presimulation fills the map, as the templates' does: as long as
/// traffic takes at 1/1.2 of the lanes' speeds to reach the end of every edge from the nearest
/// entry, plus 5 s, at most 60 s. Throws std::runtime_error when the network has no entry edge.
[[nodiscard]] RandomTraffic draw_random_traffic(const MapNetwork& n, std::uint64_t seed,
                                                int simulation_steps, double dt);

/// The .rou.xml of the traffic (vTypes, then the vehicles by departure, each with its route).
[[nodiscard]] std::string random_routes_xml(const RandomTraffic& t);

/// A vehicle of SUMO's floating-car output at one time: its front, heading (SUMO's degrees,
/// clockwise from north) and speed.
struct FcdPose {
    std::string id;
    Vec2 front{};
    double angle_deg = 0.0, speed = 0.0;
};

/// One time step of SUMO's floating-car output.
struct FcdStep {
    double time = 0.0;  ///< SUMO time, s
    std::vector<FcdPose> vehicles;
};

/// Every time step of SUMO's --fcd-output file `fcd`. Throws std::runtime_error naming the file
/// when it is not readable XML.
[[nodiscard]] std::vector<FcdStep> fcd_steps(const std::filesystem::path& fcd);
/// The vehicles at the last time step of `fcd` (as fcd_steps).
[[nodiscard]] std::vector<FcdPose> last_fcd_poses(const std::filesystem::path& fcd);

/// The vehicles too close to where the ego enters, as the templates keep it clear: within 6 m of
/// its centre whatever their heading; driving its way (heading within 60 degrees) within 5 m
/// across its heading and from 2.5 m + 2 s at their speed + 8 m behind it (they could not brake
/// for it) to 22.5 m ahead of it; or, whatever their heading, within 3 m of it at some time of
/// the next 3 s when both drive straight on at their speeds (crossing its path, or standing in
/// it where it turns), and the same with the ego along its path (turning across a lane where
/// cars stand queued: DEU_Flensburg-12).
[[nodiscard]] std::vector<std::string> in_the_ego_way(const EgoEntry& ego,
                                                      const std::vector<FcdPose>& vehicles);

/// The vehicles SUMO drives into the ego's body after it enters at SUMO time `enter_s` (the
/// presimulation's end), in the steps of `later` up to `horizon_s` after it: the ego driving its
/// path (straight on without one) at its speed, a vehicle (a car 5 m x 2 m, one of `trucks`
/// 7.5 m x 2.6 m, its centre half its length behind its front) whose body comes within 0.5 m of
/// the ego's at the same time, its centre not ahead of the ego's front. Those come from beside
/// or behind: SUMO inserts them at an entry just behind the ego or merges them from a side road
/// into its flank (RUS_Bicycle-5), where no planner could avoid them; a leader the ego would
/// drive into is left for the planner.
[[nodiscard]] std::vector<std::string> driving_into_the_ego(const EgoEntry& ego,
                                                            const std::vector<FcdStep>& later,
                                                            double enter_s,
                                                            const std::set<std::string>& trucks,
                                                            double horizon_s = 3.0);

}  // namespace frenetix::sim
