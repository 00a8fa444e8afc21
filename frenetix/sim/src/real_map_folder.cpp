// A real CommonRoad map as an interactive folder: the lanelets through netconvert into a SUMO
// network, the recorded vehicles into SUMO routes, the rest of the scenario kept.
#include <algorithm>
#include <set>
#include <stdexcept>

#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/real_map.hpp>

#include "generator_draw.hpp"
#include "tool_run.hpp"

namespace frenetix::sim {

namespace fs = std::filesystem;

std::string interactive_id(const std::string& benchmark_id) {
    const auto id = scenario::parse_benchmark_id(benchmark_id);
    if (!id)
        throw std::invalid_argument("'" + benchmark_id + "' is not a CommonRoad benchmark ID");
    if (!id->prediction_type)
        return benchmark_id + "_I-1";
    const auto dash = benchmark_id.rfind('-');
    const auto underscore = benchmark_id.rfind('_');
    return benchmark_id.substr(0, underscore + 1) + "I" + benchmark_id.substr(dash);
}

std::string fixed_net_header(const std::string& net_xml, const std::string& options) {
    const auto open = net_xml.find("<!--");
    const auto close = open == std::string::npos ? open : net_xml.find("-->", open);
    const std::string ours =
        "<!-- built from a CommonRoad map by frenetix make-interactive with "
        "netconvert, options: " +
        options + " -->";
    if (close == std::string::npos)
        return net_xml;
    return net_xml.substr(0, open) + ours + net_xml.substr(close + 3);
}

namespace {

/// The options netconvert runs with: lanes exactly as given (no normalised offset, no
/// turnarounds, no joined or removed edges, no overlap avoidance moving shapes).
const std::vector<std::string>& netconvert_options() {
    static const std::vector<std::string> o = {
        "--offset.disable-normalization", "true",  "--no-turnarounds",  "true",
        "--geometry.avoid-overlap",       "false", "--geometry.remove", "false"};
    return o;
}

void build_net(const MapNetwork& plan, const fs::path& folder, const std::string& id,
               const std::string& netconvert) {
    const fs::path plain = folder / ".plain";
    fs::create_directories(plain);
    write_file_atomically(plain / "map.nod.xml", nodes_xml(plan));
    write_file_atomically(plain / "map.edg.xml", edges_xml(plan));
    write_file_atomically(plain / "map.con.xml", connections_xml(plan));
    const fs::path net = plain / "map.net.xml";
    std::vector<std::string> argv = {netconvert,
                                     "--node-files",
                                     (plain / "map.nod.xml").string(),
                                     "--edge-files",
                                     (plain / "map.edg.xml").string(),
                                     "--connection-files",
                                     (plain / "map.con.xml").string(),
                                     "--output-file",
                                     net.string()};
    std::string options;
    for (const auto& o : netconvert_options()) {
        argv.push_back(o);
        // Named without their dashes: "--" may not appear in an XML comment.
        options += (options.empty() ? "" : " ") + (o.starts_with("--") ? o.substr(2) : o);
    }
    const int rc = run_tool(argv, plain / "netconvert.log");
    if (rc != 0 || !fs::exists(net)) {
        throw std::runtime_error(id + ": netconvert failed (exit " + std::to_string(rc) +
                                 "): " + read_text(plain / "netconvert.log").substr(0, 2000));
    }
    write_file_atomically(folder / (id + ".net.xml"), fixed_net_header(read_text(net), options));
    fs::remove_all(plain);
}

std::string sumo_config(const std::string& id, double dt) {
    // Sublanes of 0.8 m (as in CommonRoad's Frankfurt folder): a recorded vehicle departs where
    // it drives within its lane and keeps there. No teleports and no collision action: the
    // co-simulation judges collisions, as in CommonRoad's own interactive folders.
    return "<?xml version=\"1.0\" ?>\n<configuration>\n  <input>\n    <net-file value=\"" + id +
           ".net.xml\"/>\n    <route-files value=\"" + id +
           ".vehicle.rou.xml\"/>\n  </input>\n  <time>\n    <begin value=\"0\"/>\n    "
           "<step-length value=\"" +
           xml_number(dt) +
           "\"/>\n  </time>\n  <report>\n    <verbose value=\"false\"/>\n"
           "    <no-step-log value=\"true\"/>\n    <no-warnings value=\"true\"/>\n  </report>\n"
           "  <processing>\n    <lateral-resolution value=\"0.8\"/>\n    <ignore-route-errors "
           "value=\"true\"/>\n    <max-depart-delay "
           "value=\"2\"/>\n    <time-to-teleport value=\"-1\"/>\n    <collision.check-junctions "
           "value=\"false\"/>\n    <collision.action value=\"none\"/>\n  </processing>\n"
           "</configuration>\n";
}

int last_goal_step(const scenario::PlanningProblem& p) {
    int last = p.initial_state.time.start + 1;
    for (const auto& g : p.goal_states)
        last = std::max(last, g.time.end);
    return last;
}

std::string simulation_yaml(const std::string& id, const scenario::Scenario& s) {
    const auto& p = s.planning_problems().front();
    // One presimulation step: SUMO inserts the vehicles departing at 0 in its first step, so
    // that after it they stand where the recording has them at the scenario's first step.
    return "# Written by frenetix make-interactive --from " + s.meta().benchmark_id +
           " (recorded traffic; the fields frenetix simulate reads, named as in CommonRoad's "
           "simulation_config.p).\ndt: " +
           xml_number(s.dt()) + "\npresimulation_steps: 1\nsimulation_steps: " +
           std::to_string(last_goal_step(p) - p.initial_state.time.start + 10) +
           "\nrandom_seed: 0\nego_veh_length: 4.508\nego_veh_width: 1.61\n"
           "replay_cr_obstacles: true\nscenario_name: " +
           id + "\n";
}

/// The scenario as the folder's .cr.xml: its interactive ID, of the obstacles only the
/// replayed ones.
scenario::Scenario interactive_scenario(const scenario::Scenario& s, const std::string& id,
                                        const RecordedTraffic& t) {
    scenario::ScenarioData d = s.data();
    d.meta.benchmark_id = id;
    d.meta.format_version = scenario::FormatVersion::v2020a;
    d.meta.source += " | made interactive by frenetix make-interactive --from " +
                     s.meta().benchmark_id + " (recorded traffic)";
    std::set<int> replayed;
    for (const auto& [obstacle, why] : t.replayed)
        replayed.insert(obstacle);
    std::erase_if(d.obstacles,
                  [&](const scenario::Obstacle& o) { return !replayed.contains(o.id); });
    return scenario::Scenario::create(std::move(d), s.origin() + " (interactive)");
}

}  // namespace

RealMapFolder write_real_map(const scenario::Scenario& s, const fs::path& out,
                             const std::string& netconvert) {
    if (s.planning_problems().size() != 1) {
        throw std::runtime_error(s.origin() + ": has " +
                                 std::to_string(s.planning_problems().size()) +
                                 " planning problems; an interactive scenario has one");
    }
    RealMapFolder r{{}, interactive_id(s.meta().benchmark_id), {}, {}, s};
    r.folder = out / r.id;
    fs::create_directories(r.folder);
    r.network = plan_network(s, recorded_speeds(s));
    build_net(r.network, r.folder, r.id, netconvert);
    const NetGraph net = read_net(r.folder / (r.id + ".net.xml"));
    r.traffic = recorded_traffic(s, r.network, net);
    scenario::write_scenario(interactive_scenario(s, r.id, r.traffic),
                             r.folder / (r.id + ".cr.xml"));
    write_file_atomically(r.folder / (r.id + ".vehicle.rou.xml"), r.traffic.routes_xml);
    write_file_atomically(r.folder / (r.id + ".sumo.cfg"), sumo_config(r.id, s.dt()));
    write_file_atomically(r.folder / "simulation_config.yaml", simulation_yaml(r.id, s));
    return r;
}

}  // namespace frenetix::sim
