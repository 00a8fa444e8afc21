// `frenetix make-interactive`: a generated interactive scenario folder, checked before it is
// reported as made.
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/real_map.hpp>
#include <frenetix/sim/scenario_generator.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "json.hpp"

namespace frenetix::cli {

namespace {

/// The seed: digits only (a sign or a fraction would otherwise wrap or truncate silently).
std::uint64_t parse_seed(const std::string& text) {
    const bool digits = !text.empty() && text.size() <= 19 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits)
        throw std::invalid_argument("--seed: '" + text +
                                    "' is not a whole number of at most 19 digits");
    return std::stoull(text);
}

int make_interactive(const std::string& name, const std::string& seed_text, const std::string& out,
                     const std::string& route_config) {
    const std::uint64_t seed = parse_seed(seed_text);
    const auto t = sim::template_named(name);
    if (!t) {
        std::string known;
        for (const auto k : sim::all_templates())
            known += (known.empty() ? "" : ", ") + std::string(sim::to_string(k));
        throw std::invalid_argument("--template: unknown template '" + name + "' (" + known + ")");
    }
    const sim::ScenarioDraft draft = sim::draft_scenario(*t, seed);
    const auto settings = curvilinear::load_route_settings(config_file(route_config, "route.yaml"));
    const auto folder = sim::write_interactive(draft, out);
    const sim::FolderCheck check = sim::check_interactive(folder);
    // The goal reachable along a route of the lanelet graph, in the planner's frame (the
    // scenario as written: the junction templates' lanelets come from SUMO's network).
    const auto s = scenario::read_scenario(folder / (draft.id + ".cr.xml"));
    const auto route = curvilinear::analyze_route(s, s.planning_problems().front(), settings);
    bool ok = check.ok;
    std::string problems;
    for (const auto& p : check.problems)
        problems += (problems.empty() ? "" : "; ") + p;
    if (!route.route.found || !route.frame || !route.goal_covered) {
        ok = false;
        problems +=
            (problems.empty() ? "" : "; ") + std::string("no route to the goal: ") + route.reason;
    }
    const auto& d = draft.drawn;
    std::cout << "{\"benchmark_id\": " << json_string(draft.id)
              << ", \"folder\": " << json_string(folder.string())
              << ", \"ok\": " << (ok ? "true" : "false")
              << ", \"problems\": " << json_string(problems) << ", \"lanes\": " << d.lanes
              << ", \"length_m\": " << json_number(d.length_m)
              << ", \"radius_m\": " << json_number(d.radius_m)
              << ", \"speed_limit_mps\": " << json_number(d.speed_limit_mps)
              << ", \"vehicles\": " << d.vehicles << ", \"inserted\": " << check.inserted
              << ", \"teleports\": " << check.teleports
              << ", \"lane_changes\": " << route.route.lane_changes()
              << ", \"max_centre_deviation_m\": " << json_number(check.max_centre_deviation_m)
              << ", \"goal_steps\": [" << d.goal_first_step << ", " << d.goal_last_step << "]}\n";
    if (!ok)
        std::cerr << "error: " << draft.id
                  << ": the generated scenario fails its checks: " << problems << "\n";
    return ok ? kExitOk : kExitFailure;
}

std::string problems_json(const std::vector<std::string>& problems) {
    std::string out = "[";
    for (const auto& p : problems)
        out += (out.size() > 1 ? ", " : "") + json_string(p);
    return out + "]";
}

/// What the traffic became: the recorded vehicles replayed (and why) and the routes repaired,
/// or what the random traffic drew.
std::string traffic_json(const sim::RealMapFolder& f) {
    if (f.kind == sim::MapTraffic::random) {
        const auto& r = f.random;
        std::string entries = "[";
        for (const auto& e : r.entries)
            entries += (entries.size() > 1 ? ", " : "") + json_string(e);
        return "\"traffic\": \"random\", \"seed\": " + std::to_string(r.seed) +
               ", \"density_per_km\": " + json_number(r.density_per_km) +
               ", \"entries\": " + entries +
               "], \"departures\": " + std::to_string(r.departures.size()) +
               ", \"cleared\": " + std::to_string(r.cleared.size()) +
               ", \"crashed\": " + std::to_string(r.crashed.size()) +
               ", \"presimulation_steps\": " + std::to_string(r.presimulation_steps);
    }
    std::string replayed = "[";
    for (const auto& [id, why] : f.traffic.replayed)
        replayed += std::string(replayed.size() > 1 ? ", " : "") +
                    "{\"obstacle\": " + std::to_string(id) + ", \"reason\": " + json_string(why) +
                    "}";
    int repaired = 0;
    for (const auto& d : f.traffic.departures)
        repaired += d.repaired ? 1 : 0;
    return "\"traffic\": \"recorded\", \"routes_repaired\": " + std::to_string(repaired) +
           ", \"replayed\": " + replayed + "]";
}

/// `--from`: a real map made interactive, with its recorded or random traffic, and checked.
int make_from_map(const std::string& file, const std::string& out, const std::string& route_config,
                  const sim::RealMapOptions& options) {
    const auto s = scenario::read_scenario(file);
    const auto settings = curvilinear::load_route_settings(config_file(route_config, "route.yaml"));
    const sim::RealMapFolder f = sim::write_real_map(s, out, options);
    sim::RealMapCheck c = sim::check_real_map(f);
    // The goal reachable along a route of the lanelet graph, as the planner will look for it.
    const auto written = scenario::read_scenario(f.folder / (f.id + ".cr.xml"));
    const auto route =
        curvilinear::analyze_route(written, written.planning_problems().front(), settings);
    if (!route.route.found || !route.frame || !route.goal_covered) {
        c.problems.push_back("no route to the goal: " + route.reason);
        c.ok = false;
    }
    std::cout << "{\"benchmark_id\": " << json_string(f.id)
              << ", \"from\": " << json_string(s.meta().benchmark_id)
              << ", \"folder\": " << json_string(f.folder.string())
              << ", \"ok\": " << (c.ok ? "true" : "false") << ", " << traffic_json(f)
              << ", \"edges\": " << f.network.edges.size()
              << ", \"nodes\": " << f.network.nodes.size() << ", \"lanes\": " << c.lanes
              << ", \"internal_lanes\": " << c.internal_lanes
              << ", \"max_centre_deviation_m\": " << json_number(c.max_centre_deviation_m)
              << ", \"max_end_deviation_m\": " << json_number(c.max_end_deviation_m)
              << ", \"max_internal_deviation_m\": " << json_number(c.max_internal_deviation_m)
              << ", \"max_width_deviation_m\": " << json_number(c.max_width_deviation_m)
              << ", \"connections\": " << c.connections_expected
              << ", \"connections_missing\": " << c.connections_missing
              << ", \"connections_extra\": " << c.connections_extra
              << ", \"vehicles\": " << c.vehicles
              << ", \"placed_as_recorded\": " << c.placed_as_recorded
              << ", \"max_position_error_m\": " << json_number(c.max_position_error_m)
              << ", \"max_heading_error_deg\": " << json_number(c.max_heading_error_deg)
              << ", \"inserted\": " << c.inserted << ", \"teleports\": " << c.teleports
              << ", \"collisions\": " << c.collisions
              << ", \"notes\": " << problems_json(f.network.notes)
              << ", \"problems\": " << problems_json(c.problems) << "}\n";
    if (!c.ok)
        std::cerr << "error: " << f.id << ": the converted scenario fails " << c.problems.size()
                  << " check(s); the first: " << c.problems.front() << "\n";
    return c.ok ? kExitOk : kExitFailure;
}

}  // namespace

void add_make_interactive_command(CLI::App& app, Action& action) {
    auto name = std::make_shared<std::string>();
    auto seed = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    auto from = std::make_shared<std::string>();
    auto traffic = std::make_shared<std::string>("recorded");
    CLI::App* cmd = app.add_subcommand(
        "make-interactive",
        "Generate an interactive scenario folder OUT/ZAM_<Template>-<seed>_1_I-1/ in the layout of "
        "CommonRoad's (<id>.cr.xml 2020a with lanelets, speed limit and planning problem; "
        "<id>.net.xml built by SUMO's netconvert; <id>.vehicle.rou.xml; <id>.sumo.cfg; "
        "simulation_config.yaml), the same for the same seed. Then checks it: read back by the "
        "project's reader and validator, every SUMO lane within 5 cm of its lanelet's centre "
        "line, a route to the goal, SUMO inserting the traffic with no teleport (after 60 s "
        "stuck) over the scenario's duration. Prints one JSON line (what the seed drew and the "
        "checks); exit 0 when every check passes, 1 when one fails (named on stderr), 2 on "
        "bad input. Templates: highway (2-4 lanes, one curve, the goal on the far lane), overtake "
        "(a slow truck ahead on the ego's lane, the goal due before the ego could reach it "
        "behind the truck), merge (an on-ramp whose acceleration lane ends), lane_drop (the ego's "
        "lane ends), t_junction and crossroads (signal-free, priority to the main road; the ego "
        "turns left across traffic, turns right into it or crosses). The junction templates' "
        "lanelets are the lanes of the network netconvert builds.");
    auto* tmpl = cmd->add_option("--template", *name, "scenario template (or --from)");
    auto* seed_opt = cmd->add_option(
        "--seed", *seed,
        "the seed (a whole number): of the template, or with --from and --traffic random of the "
        "traffic");
    cmd->add_option("--from", *from,
                    "a CommonRoad scenario whose map becomes the interactive scenario "
                    "OUT/<id with I-N for T-N>/: its lanelets as a SUMO network (neighbours as "
                    "one edge, intersections as junctions, every connection from the "
                    "successors), its recorded vehicles as SUMO vehicles departing as "
                    "recorded, bicycles, pedestrians and static obstacles replayed as "
                    "recorded. Checks: SUMO lanes within 5 cm of the centre lines and ends, "
                    "widths within 10 cm, connections equal to the successors, every vehicle "
                    "within 0.3 m and 5 deg at its first step, a replay without teleport or "
                    "collision, a route to the goal")
        ->excludes(tmpl)
        ->check(CLI::ExistingFile);
    cmd->add_option("--traffic", *traffic,
                    "with --from: the traffic, recorded (default: the scenario's vehicles) or "
                    "random (seeded by --seed, default 0: arrivals on every entry edge at the "
                    "templates' densities and drivers, random routes, presimulated until the "
                    "map is filled, the ego's entry kept clear; no obstacle of the scenario "
                    "kept)")
        ->check(CLI::IsMember({"recorded", "random"}));
    cmd->add_option("--out", *out, "folder to write the scenario folder into")->required();
    cmd->add_option("--route-config", *config,
                    config_help("YAML with the route settings of the goal check", "route.yaml"));
    cmd->callback([&action, name, seed, out, config, from, traffic, tmpl, seed_opt] {
        const bool generate = tmpl->count() > 0 && seed_opt->count() > 0;
        const bool seeded = seed_opt->count() > 0;
        action = [name, seed, out, config, from, traffic, generate, seeded] {
            if (!from->empty()) {
                sim::RealMapOptions options;
                options.traffic =
                    *traffic == "random" ? sim::MapTraffic::random : sim::MapTraffic::recorded;
                if (seeded && options.traffic == sim::MapTraffic::recorded)
                    throw std::invalid_argument("--seed: recorded traffic draws nothing");
                options.seed = seeded ? parse_seed(*seed) : 0;
                return make_from_map(*from, *out, *config, options);
            }
            if (!generate)
                throw std::invalid_argument(
                    "make-interactive needs --template and --seed, or "
                    "--from");
            return make_interactive(*name, *seed, *out, *config);
        };
    });
}

}  // namespace frenetix::cli
