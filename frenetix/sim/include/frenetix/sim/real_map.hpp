#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <frenetix/scenario/scenario.hpp>
#include <frenetix/sim/map_network.hpp>
#include <frenetix/sim/random_traffic.hpp>
#include <frenetix/sim/recorded_traffic.hpp>

namespace frenetix::sim {

/// A scenario's benchmark ID as an interactive one: its prediction part (`T-N`, `S-N`, ...)
/// written `I-N` (`_I-1` appended where it has none). Throws std::invalid_argument naming the ID
/// when it is not a benchmark ID.
[[nodiscard]] std::string interactive_id(const std::string& benchmark_id);

/// The traffic SUMO drives on a converted map.
enum class MapTraffic {
    recorded,  ///< the scenario's vehicles, departing as recorded
    random,    ///< seeded traffic on every entry edge (random_traffic.hpp)
};

/// How write_real_map converts: the traffic, its seed (random traffic; also SUMO's seed) and the
/// SUMO tools.
struct RealMapOptions {
    MapTraffic traffic = MapTraffic::recorded;
    std::uint64_t seed = 0;
    std::string netconvert = "netconvert", sumo = "sumo";
};

/// What a real map became.
struct RealMapFolder {
    std::filesystem::path folder;
    std::string id;
    MapNetwork network;       ///< as planned (what netconvert was given)
    RecordedTraffic traffic;  ///< the recorded vehicles as SUMO departs them (recorded traffic)
    scenario::Scenario original;
    MapTraffic kind = MapTraffic::recorded;
    RandomTraffic random;  ///< what was drawn (random traffic)
    int presimulation_steps = 1;
    /// SUMO steps the check replays: to the goal's last step and every recorded departure, or
    /// the presimulation and the simulation of random traffic.
    int replay_steps = 0;
    int sumo_seed = 0;
};

/// Writes `out`/<id>/ in the layout of CommonRoad's interactive folders from the scenario `s`
/// (read from a file): <id>.cr.xml (2020a: the lanelets, signs, lights, intersections and
/// planning problem; of the obstacles only those replayed as recorded, none with random
/// traffic), <id>.net.xml built by netconvert from the lanelets (plan_network),
/// <id>.vehicle.rou.xml with the recorded vehicles (recorded_traffic) or the random traffic
/// (draw_random_traffic, the vehicles in the ego's way at the end of the presimulation removed
/// by SUMO runs of it), <id>.sumo.cfg and simulation_config.yaml. The same input and options
/// give the same files: netconvert's header (its date and paths) is replaced by a fixed one.
/// Throws std::runtime_error naming the scenario and the step when netconvert or sumo fails or
/// the scenario has not exactly one planning problem.
RealMapFolder write_real_map(const scenario::Scenario& s, const std::filesystem::path& out,
                             const RealMapOptions& options = {});

/// netconvert's output with its leading comment (generation date, input paths) replaced by a
/// fixed one naming the options.
[[nodiscard]] std::string fixed_net_header(const std::string& net_xml, const std::string& options);

}  // namespace frenetix::sim

namespace frenetix::sim {

/// The checks of a converted real map (make-interactive prints them and fails when one fails).
struct RealMapCheck {
    bool ok = false;
    std::vector<std::string> problems;  ///< empty when ok; each names the lanelet or vehicle
    int lanes = 0, internal_lanes = 0;
    /// Normal lanes against their lanelets' centre lines (both ways, at the vertices), their end
    /// points against the lanelets' ends, internal lanes against the joined centre lines of the
    /// interior lanelets, and lane widths against the lanelets' median widths.
    double max_centre_deviation_m = 0.0, max_end_deviation_m = 0.0;
    double max_internal_deviation_m = 0.0, max_width_deviation_m = 0.0;
    int connections_expected = 0, connections_missing = 0, connections_extra = 0;
    /// The recorded vehicles SUMO drives, those present at their first step within 0.3 m and 5
    /// degrees of their recorded state, and the worst errors.
    int vehicles = 0, placed_as_recorded = 0;
    double max_position_error_m = 0.0, max_heading_error_deg = 0.0;
    int teleports = -1, collisions = -1;  ///< over the replay without an ego
    int inserted = -1;                    ///< vehicles SUMO inserted over it
};

/// Checks a folder write_real_map wrote: the network read back (read_net) lane by lane and
/// connection by connection against the lanelets, and the traffic replayed by `sumo` without an
/// ego (teleports after 60 s stuck, collisions on lanes and in junctions counted).
[[nodiscard]] RealMapCheck check_real_map(const RealMapFolder& f, const std::string& sumo = "sumo");

}  // namespace frenetix::sim
