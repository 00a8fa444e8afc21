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

std::string simulation_yaml(const RealMapFolder& f) {
    const auto& s = f.original;
    const auto& p = s.planning_problems().front();
    const bool recorded = f.kind == MapTraffic::recorded;
    // Recorded traffic: one presimulation step, since SUMO inserts the vehicles departing at 0 in
    // its first step, so that after it they stand where the recording has them at the
    // scenario's first step. Random traffic: long enough to fill the map.
    return "# Written by frenetix make-interactive --from " + s.meta().benchmark_id +
           (recorded ? " (recorded traffic"
                     : " (random traffic, seed " + std::to_string(f.random.seed)) +
           "; the fields frenetix simulate reads, named as in CommonRoad's "
           "simulation_config.p).\ndt: " +
           xml_number(s.dt()) + "\npresimulation_steps: " + std::to_string(f.presimulation_steps) +
           "\nsimulation_steps: " +
           std::to_string(last_goal_step(p) - p.initial_state.time.start + 10) +
           "\nrandom_seed: " + std::to_string(f.sumo_seed) +
           "\nego_veh_length: 4.508\nego_veh_width: 1.61\nreplay_cr_obstacles: " +
           (recorded ? "true" : "false") + "\nscenario_name: " + f.id + "\n";
}

/// The scenario as the folder's .cr.xml: its interactive ID, of the obstacles only the
/// replayed ones (with random traffic none).
scenario::Scenario interactive_scenario(const RealMapFolder& f) {
    const auto& s = f.original;
    scenario::ScenarioData d = s.data();
    d.meta.benchmark_id = f.id;
    d.meta.format_version = scenario::FormatVersion::v2020a;
    d.meta.source += " | made interactive by frenetix make-interactive --from " +
                     s.meta().benchmark_id +
                     (f.kind == MapTraffic::recorded
                          ? std::string(" (recorded traffic)")
                          : " (random traffic, seed " + std::to_string(f.random.seed) + ")");
    // Random traffic replaces all of the recording: SUMO's vehicles would drive through a
    // replayed one.
    std::set<int> replayed;
    for (const auto& [obstacle, why] : f.traffic.replayed)
        replayed.insert(obstacle);
    std::erase_if(d.obstacles,
                  [&](const scenario::Obstacle& o) { return !replayed.contains(o.id); });
    return scenario::Scenario::create(std::move(d), s.origin() + " (interactive)");
}

/// Random traffic: SUMO to the end of the presimulation, the vehicles then in the ego's way
/// removed, again until none is (at most six rounds, as the templates do).
void clear_ego_entry(RealMapFolder& f, const EgoEntry& ego, const std::string& sumo) {
    const fs::path rou = f.folder / (f.id + ".vehicle.rou.xml"), fcd = f.folder / ".clear_fcd.xml",
                   log = f.folder / ".clear_sumo.log";
    for (int round = 0;; ++round) {
        write_file_atomically(rou, random_routes_xml(f.random));
        const int rc =
            run_tool({sumo, "-c", (f.folder / (f.id + ".sumo.cfg")).string(), "--end",
                      xml_number(f.presimulation_steps * f.original.dt()), "--fcd-output",
                      fcd.string(), "--seed", std::to_string(f.sumo_seed)},
                     log);
        if (rc != 0) {
            throw std::runtime_error(f.id + ": sumo failed over the presimulation (exit " +
                                     std::to_string(rc) + "): " + read_text(log).substr(0, 2000));
        }
        const auto ids = in_the_ego_way(ego, last_fcd_poses(fcd));
        if (ids.empty() || round == 6)
            break;
        const std::set<std::string> out(ids.begin(), ids.end());
        std::erase_if(f.random.departures,
                      [&](const RandomDeparture& d) { return out.contains(d.id); });
        f.random.cleared.insert(f.random.cleared.end(), ids.begin(), ids.end());
    }
    fs::remove(fcd);
    fs::remove(log);
}

void write_traffic(RealMapFolder& f, const NetGraph& net, const RealMapOptions& o) {
    const auto& s = f.original;
    const auto& p = s.planning_problems().front();
    const int simulation_steps = last_goal_step(p) - p.initial_state.time.start + 10;
    if (o.traffic == MapTraffic::recorded) {
        f.traffic = recorded_traffic(s, f.network, net);
        int last = p.initial_state.time.start + 1;
        for (const auto& g : p.goal_states)
            last = std::max(last, g.time.end);
        for (const auto& d : f.traffic.departures)
            last = std::max(last, d.step);
        f.replay_steps = last + 1;
        write_file_atomically(f.folder / (f.id + ".vehicle.rou.xml"), f.traffic.routes_xml);
        write_file_atomically(f.folder / (f.id + ".sumo.cfg"), sumo_config(f.id, s.dt()));
        return;
    }
    const EgoEntry ego{p.initial_state.position, p.initial_state.orientation.value(),
                       p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0};
    f.random = draw_random_traffic(f.network, o.seed, simulation_steps, s.dt());
    f.presimulation_steps = f.random.presimulation_steps;
    f.replay_steps = f.presimulation_steps + simulation_steps;
    write_file_atomically(f.folder / (f.id + ".sumo.cfg"), sumo_config(f.id, s.dt()));
    clear_ego_entry(f, ego, o.sumo);
}

}  // namespace

RealMapFolder write_real_map(const scenario::Scenario& s, const fs::path& out,
                             const RealMapOptions& options) {
    if (s.planning_problems().size() != 1) {
        throw std::runtime_error(s.origin() + ": has " +
                                 std::to_string(s.planning_problems().size()) +
                                 " planning problems; an interactive scenario has one");
    }
    RealMapFolder r{.folder = {},
                    .id = interactive_id(s.meta().benchmark_id),
                    .network = {},
                    .traffic = {},
                    .original = s,
                    .kind = options.traffic,
                    .random = {},
                    .presimulation_steps = 1,
                    .replay_steps = 0,
                    .sumo_seed = 0};
    // SUMO's seed: a whole number it takes (as the templates write theirs).
    r.sumo_seed = static_cast<int>(options.seed % 100000);
    r.folder = out / r.id;
    fs::create_directories(r.folder);
    r.network = plan_network(
        s, options.traffic == MapTraffic::recorded ? recorded_speeds(s) : std::map<int, double>{});
    build_net(r.network, r.folder, r.id, options.netconvert);
    const NetGraph net = read_net(r.folder / (r.id + ".net.xml"));
    write_traffic(r, net, options);
    scenario::write_scenario(interactive_scenario(r), r.folder / (r.id + ".cr.xml"));
    write_file_atomically(r.folder / "simulation_config.yaml", simulation_yaml(r));
    return r;
}

}  // namespace frenetix::sim
