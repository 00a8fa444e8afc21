#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::sim {

/// The road layouts the generator draws interactive scenarios from.
enum class ScenarioTemplate {
    highway,     ///< a multi-lane highway, the goal on the far lane: lane changes are needed
    overtake,    ///< a slow truck ahead on the ego's lane, the goal due before it gets there
    merge,       ///< the ego on an on-ramp whose acceleration lane ends: it must merge
    lane_drop,   ///< the ego on the right lane of a carriageway that loses that lane
    t_junction,  ///< a signal-free T junction, the ego turning (across traffic or into it)
    crossroads,  ///< a signal-free four-way junction, the ego crossing or turning across traffic
};

/// Every template, in the order the corpus script takes them.
[[nodiscard]] const std::vector<ScenarioTemplate>& all_templates();

[[nodiscard]] std::string_view to_string(ScenarioTemplate t);
/// The template called `name` (as to_string gives it: "highway", "t_junction", ...), or none.
[[nodiscard]] std::optional<ScenarioTemplate> template_named(std::string_view name);

/// A generated scenario's benchmark ID: ZAM_<Template>-<seed>_1_I-1 (template capitalised).
[[nodiscard]] std::string generated_id(ScenarioTemplate t, std::uint64_t seed);

/// What the seed drew (for the report and the tests).
struct DrawnParameters {
    int lanes = 0;
    double length_m = 0.0;
    double radius_m = 0.0;  ///< of the one curve (0: straight)
    double speed_limit_mps = 0.0;
    double density_veh_per_km_lane = 0.0;
    int vehicles = 0;
    double ego_speed_mps = 0.0;
    double goal_s_m = 0.0;
    int goal_first_step = 0, goal_last_step = 0;
};

/// For the templates whose roads meet at junctions the lanelets are SUMO's own lanes (netconvert
/// draws the lanes through a junction): the draft says where the ego starts and the goal lies on
/// SUMO lanes, and write_interactive builds the CommonRoad scenario from the network it built.
struct ProblemOnNet {
    scenario::ScenarioMetadata meta;
    scenario::LaneletType lanelet_type = scenario::LaneletType::highway;
    double ego_speed_mps = 0.0;
    std::vector<std::string> goal_lanes;            ///< SUMO lane IDs, one goal box on each
    double goal_pos_m = 0.0, goal_length_m = 30.0;  ///< where the boxes start along the lanes
    int goal_first_step = 0, goal_last_step = 0;
};

/// The files of one scenario before netconvert: the CommonRoad scenario (lanelets, speed limit,
/// planning problem; no obstacles, SUMO drives the traffic) and SUMO's plain network and routes.
struct ScenarioDraft {
    std::string id;
    std::uint64_t seed = 0;
    /// Set by draft_scenario for the carriageway templates (highway, overtake); for the others
    /// `on_net` is, and the scenario is made from the network (see scenario_of).
    std::optional<scenario::Scenario> scenario;
    std::optional<ProblemOnNet> on_net;
    std::string nodes_xml, edges_xml, routes_xml;  ///< SUMO plain XML (netconvert input) and routes
    std::string connections_xml;                   ///< empty: netconvert guesses them
    int presimulation_steps = 0;
    int simulation_steps = 0;
    double dt = 0.1;
    DrawnParameters drawn;
    /// Where the ego enters SUMO's traffic (its SUMO lane, the ego centre's distance along it,
    /// the lanes beside it): write_interactive keeps that stretch clear.
    std::string ego_lane;
    double ego_lane_pos_m = 0.0;
    std::vector<std::string> neighbour_lanes;
};

/// Draws a scenario of template `t` from `seed` (the same seed gives the same draft everywhere:
/// the generator maps mt19937_64's standardised output itself).
[[nodiscard]] ScenarioDraft draft_scenario(ScenarioTemplate t, std::uint64_t seed);

/// The draft's CommonRoad scenario: `scenario` as drafted, or built on the SUMO network `net`
/// (the .net.xml netconvert wrote) from `on_net`. Throws std::runtime_error naming the lane when
/// the draft's lanes are not in the network.
[[nodiscard]] scenario::Scenario scenario_of(const ScenarioDraft& draft,
                                             const std::filesystem::path& net);

/// Writes the complete folder `out`/<id>/ in the layout of CommonRoad's interactive scenarios:
/// <id>.cr.xml (2020a), <id>.net.xml (built by `netconvert` from the plain XML, which is not
/// kept), <id>.vehicle.rou.xml, <id>.sumo.cfg, simulation_config.yaml. The ego enters the traffic
/// at the end of the presimulation: vehicles that would then be too close behind it in its lane
/// (less than 2 s at their speed plus 8 m) or level with it are taken out of the routes (SUMO
/// run again until none is, at most 6 times). Returns the folder. Throws std::runtime_error
/// naming the step when netconvert or sumo cannot be run or fails.
std::filesystem::path write_interactive(const ScenarioDraft& draft,
                                        const std::filesystem::path& out,
                                        const std::string& netconvert = "netconvert",
                                        const std::string& sumo = "sumo");

/// A written folder checked before use.
struct FolderCheck {
    bool ok = false;
    std::vector<std::string> problems;    ///< empty when ok
    double max_centre_deviation_m = 0.0;  ///< SUMO lane shapes against the lanelet centre lines
    int teleports = -1;                   ///< reported by SUMO over the scenario's duration
    int inserted = -1;                    ///< vehicles SUMO inserted
};

/// Reads the folder back (the project's reader and validator), compares every SUMO lane's shape
/// with the centre line of its lanelet (within `tolerance_m`), and runs `sumo` over the
/// presimulation and simulation steps, which must insert traffic and teleport none.
[[nodiscard]] FolderCheck check_interactive(const std::filesystem::path& folder,
                                            double tolerance_m = 0.05,
                                            const std::string& sumo = "sumo");

}  // namespace frenetix::sim
