// A real CommonRoad map as an interactive folder: the lanelets through netconvert into a SUMO
// network, the recorded vehicles into SUMO routes, the rest of the scenario kept.
#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <stdexcept>

#include <frenetix/curvilinear/reference_path.hpp>
#include <frenetix/curvilinear/route.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/real_map.hpp>

#include "generator_draw.hpp"
#include "insertion_poses.hpp"
#include "replay_faults.hpp"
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

/// netconvert over the plain XML of `plan`, with the traffic lights' programs `tll` (none when
/// empty), into `folder/<id>.net.xml`.
void build_net(const MapNetwork& plan, const std::string& tll, const fs::path& folder,
               const std::string& id, const std::string& netconvert) {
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
    if (!tll.empty()) {
        write_file_atomically(plain / "map.tll.xml", tll);
        argv.insert(argv.end(), {"--tllogic-files", (plain / "map.tll.xml").string()});
    }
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
    std::string handed_over;
    for (const auto& d : f.traffic.departures) {
        if (d.step > s.find_obstacle(d.obstacle)->initial_state->time.start)
            handed_over += (handed_over.empty() ? "" : ", ") + std::to_string(d.obstacle);
    }
    if (!handed_over.empty())
        handed_over = "handed_over: [" + handed_over + "]\n";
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
           (recorded ? "true" : "false") + "\nscenario_name: " + f.id + "\n" + handed_over;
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
    // A vehicle SUMO departs after its first step is replayed until the step before.
    for (const auto& dep : f.traffic.departures) {
        const auto o =
            std::find_if(d.obstacles.begin(), d.obstacles.end(),
                         [&](const scenario::Obstacle& x) { return x.id == dep.obstacle; });
        if (o != d.obstacles.end()) {
            std::erase_if(o->trajectory,
                          [&](const scenario::State& st) { return st.time.start >= dep.step; });
        }
    }
    return scenario::Scenario::create(std::move(d), s.origin() + " (interactive)");
}

/// The vehicles in the ego's way: at the presimulation's end (`steps` up to `enter_s`) close to
/// where it enters, and over the 3 s after it driving into its body.
std::vector<std::string> in_the_way(const RealMapFolder& f, const EgoEntry& ego,
                                    const std::vector<FcdStep>& steps, double enter_s) {
    std::vector<FcdPose> at_entry;
    for (const auto& step : steps) {
        if (step.time <= enter_s + 1e-6)
            at_entry = step.vehicles;
    }
    std::set<std::string> trucks;
    for (const auto& d : f.random.departures) {
        if (d.truck)
            trucks.insert(d.id);
    }
    auto ids = in_the_ego_way(ego, at_entry);
    for (auto& id : driving_into_the_ego(ego, steps, enter_s, trucks)) {
        if (std::find(ids.begin(), ids.end(), id) == ids.end())
            ids.push_back(std::move(id));
    }
    return ids;
}

/// Random traffic: SUMO to 3 s past the end of the presimulation, the vehicles in the ego's way
/// removed, again until none is (at most six rounds, as the templates do).
void clear_ego_entry(RealMapFolder& f, const EgoEntry& ego, const std::string& sumo) {
    const fs::path rou = f.folder / (f.id + ".vehicle.rou.xml"), fcd = f.folder / ".clear_fcd.xml",
                   log = f.folder / ".clear_sumo.log";
    const double enter_s = f.presimulation_steps * f.original.dt();
    for (int round = 0;; ++round) {
        write_file_atomically(rou, random_routes_xml(f.random));
        const int rc = run_tool({sumo, "-c", (f.folder / (f.id + ".sumo.cfg")).string(), "--end",
                                 xml_number(enter_s + 3.0), "--fcd-output", fcd.string(), "--seed",
                                 std::to_string(f.sumo_seed)},
                                log);
        if (rc != 0) {
            throw std::runtime_error(f.id + ": sumo failed over the presimulation (exit " +
                                     std::to_string(rc) + "): " + read_text(log).substr(0, 2000));
        }
        const auto ids = in_the_way(f, ego, fcd_steps(fcd), enter_s);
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

/// Random traffic: SUMO replays it as the check will, and the vehicles that drive into another
/// (SUMO's junction model lets a car wait inside a junction where another's path passes it,
/// e.g. on a roundabout that is one CommonRoad intersection) or are teleported out of a jam are
/// removed. Returns how many were.
std::size_t remove_crashing(RealMapFolder& f, const std::string& sumo) {
    const fs::path collisions = f.folder / ".crash_collisions.xml",
                   log = f.folder / ".crash_sumo.log";
    const int rc =
        run_tool({sumo, "-c", (f.folder / (f.id + ".sumo.cfg")).string(), "--end",
                  xml_number(f.replay_steps * f.original.dt()), "--time-to-teleport", "60",
                  "--collision.action", "warn", "--collision.check-junctions", "true",
                  "--collision.mingap-factor", "0", "--collision-output", collisions.string(),
                  "--no-warnings", "false", "--seed", std::to_string(f.sumo_seed)},
                 log);
    const std::string messages = read_text(log);
    const std::set<std::string> out = crashing_vehicles(read_text(collisions), messages);
    fs::remove(collisions);
    fs::remove(log);
    if (rc != 0) {
        throw std::runtime_error(f.id + ": sumo failed replaying the random traffic (exit " +
                                 std::to_string(rc) + "): " + messages.substr(0, 2000));
    }
    std::erase_if(f.random.departures,
                  [&](const RandomDeparture& d) { return out.contains(d.id); });
    f.random.crashed.insert(f.random.crashed.end(), out.begin(), out.end());
    return out.size();
}

/// Whether a vehicle SUMO takes over from the replay after its first step would enter within
/// 1 m of one SUMO drives there then: SUMO's vehicles drive differently from their recordings
/// and did not see it while it was replayed.
bool blocked(const scenario::Scenario& s, const RecordedDeparture& d,
             const std::vector<std::pair<std::string, FirstSeen>>& others) {
    const auto& o = *s.find_obstacle(d.obstacle);
    for (const auto& [id, pose] : others) {
        if (id == std::to_string(d.obstacle))
            continue;
        int other = 0;  // the route file's vehicles are named by their obstacle IDs
        const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), other);
        const auto* v =
            ec == std::errc{} && end == id.data() + id.size() ? s.find_obstacle(other) : nullptr;
        if (v != nullptr && overlaps_recorded(pose, *v, o, d.step, 1.0))
            return true;
    }
    return false;
}

/// Recorded traffic: each vehicle departs at the first step it can be inserted as recorded.
/// SUMO runs the departures, and one it inserted off its recorded state (its back on another
/// lane than the placement assumes, a lateral offset it did not take) is deferred to a later
/// step (1, 2, 4, ... steps in the rounds), again until SUMO inserts each within the check's
/// tolerances (at most eight rounds).
void write_recorded_traffic(RealMapFolder& f, const NetGraph& net, const std::string& sumo) {
    const auto& s = f.original;
    const auto& p = s.planning_problems().front();
    const fs::path rou = f.folder / (f.id + ".vehicle.rou.xml"), fcd = f.folder / ".place_fcd.xml",
                   log = f.folder / ".place_sumo.log";
    write_file_atomically(f.folder / (f.id + ".sumo.cfg"), sumo_config(f.id, s.dt()));
    std::map<int, int> not_before;
    for (int round = 0;; ++round) {
        f.traffic = recorded_traffic(s, f.network, net, not_before);
        int last = p.initial_state.time.start + 1;
        for (const auto& g : p.goal_states)
            last = std::max(last, g.time.end);
        int last_departure = 0;
        for (const auto& d : f.traffic.departures)
            last_departure = std::max(last_departure, d.step);
        f.replay_steps = std::max(last, last_departure) + 1;
        write_file_atomically(rou, f.traffic.routes_xml);
        if (round == 8 || f.traffic.departures.empty())
            break;
        const int rc = run_tool({sumo, "-c", (f.folder / (f.id + ".sumo.cfg")).string(), "--end",
                                 xml_number((last_departure + 1) * s.dt()), "--fcd-output",
                                 fcd.string(), "--seed", std::to_string(f.sumo_seed)},
                                log);
        if (rc != 0) {
            throw std::runtime_error(f.id + ": sumo failed placing the recorded vehicles (exit " +
                                     std::to_string(rc) + "): " + read_text(log).substr(0, 2000));
        }
        const auto seen = first_seen(fcd);
        std::set<int> handovers;
        for (const auto& d : f.traffic.departures)
            if (d.step > s.find_obstacle(d.obstacle)->initial_state->time.start)
                handovers.insert(d.step);
        const auto others = fcd_at(fcd, handovers, s.dt());
        std::size_t deferred = 0;
        for (const auto& d : f.traffic.departures) {
            const auto& o = *s.find_obstacle(d.obstacle);
            const InsertionError e = insertion_error(o, d, seen, s.dt());
            if ((e.present && !e.ok()) ||
                (handovers.contains(d.step) && o.initial_state->time.start < d.step &&
                 blocked(s, d, others.at(d.step)))) {
                not_before[d.obstacle] = d.step + (1 << round);
                ++deferred;
            }
        }
        if (deferred == 0)
            break;
    }
    fs::remove(fcd);
    fs::remove(log);
}

void write_traffic(RealMapFolder& f, const NetGraph& net, const RealMapOptions& o) {
    const auto& s = f.original;
    const auto& p = s.planning_problems().front();
    if (o.traffic == MapTraffic::recorded) {
        write_recorded_traffic(f, net, o.sumo);
        return;
    }
    // Its path as the planner's route has it (default settings): the lanes it will drive.
    const curvilinear::Route route = curvilinear::plan_route(s, p, curvilinear::RouteConfig{});
    const EgoEntry ego{
        p.initial_state.position, p.initial_state.orientation.value(),
        p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0,
        route.found ? curvilinear::join_centre_lines(s, route, curvilinear::ReferencePathConfig{})
                    : std::vector<Vec2>{}};
    write_file_atomically(f.folder / (f.id + ".sumo.cfg"), sumo_config(f.id, s.dt()));
    clear_ego_entry(f, ego, o.sumo);
    // Fewer vehicles change how the rest drive: the ego's entry is cleared again each time.
    for (int round = 0; round < 4 && remove_crashing(f, o.sumo) > 0; ++round)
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
    // SUMO's time 0 is the recording's step 0 for recorded traffic (its vehicles depart at their
    // steps); random traffic is drawn first, since the ego enters (the planning problem's first
    // step) after its presimulation.
    const auto& p = s.planning_problems().front();
    int step_at_start = 0;
    if (options.traffic == MapTraffic::random) {
        const int simulation_steps = last_goal_step(p) - p.initial_state.time.start + 10;
        r.random = draw_random_traffic(r.network, options.seed, simulation_steps, s.dt());
        r.presimulation_steps = r.random.presimulation_steps;
        r.replay_steps = r.presimulation_steps + simulation_steps;
        step_at_start = p.initial_state.time.start - r.presimulation_steps;
    }
    build_net(r.network, tll_xml(r.network, s, step_at_start), r.folder, r.id, options.netconvert);
    const NetGraph net = read_net(r.folder / (r.id + ".net.xml"));
    write_traffic(r, net, options);
    scenario::write_scenario(interactive_scenario(r), r.folder / (r.id + ".cr.xml"));
    write_file_atomically(r.folder / "simulation_config.yaml", simulation_yaml(r));
    return r;
}

}  // namespace frenetix::sim
