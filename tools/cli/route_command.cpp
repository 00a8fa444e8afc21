#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "json.hpp"

namespace frenetix::cli {

namespace {
std::string report_json(const curvilinear::RouteReport& r) {
    std::ostringstream os;
    const bool found = r.route.found && r.frame.has_value();
    os << "{\"planning_problem\": " << r.planning_problem
       << ", \"found\": " << (found ? "true" : "false") << ", \"reason\": " << json_string(r.reason)
       << ", \"lanelets\": [";
    for (std::size_t i = 0; i < r.route.lanelets.size(); ++i) {
        os << (i ? ", " : "") << r.route.lanelets[i];
    }
    os << "], \"lane_changes\": " << r.route.lane_changes()
       << ", \"reference_length_m\": " << json_number(r.reference_length_m)
       << ", \"max_curvature\": " << json_number(r.max_curvature)
       << ", \"max_curvature_rate\": " << json_number(r.max_curvature_rate)
       << ", \"initial_in_domain\": " << (r.initial_in_domain ? "true" : "false")
       << ", \"goal_covered\": " << (r.goal_covered ? "true" : "false") << "}";
    return os.str();
}
}  // namespace

void add_route_command(CLI::App& app, Action& action) {
    auto file = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "route",
        "Plan a route through the lanelet graph for every planning problem, build the smoothed "
        "reference path and its curvilinear frame, and print one JSON object per planning "
        "problem (one per line):\n"
        "  {\"planning_problem\", \"found\", \"reason\", \"lanelets\": [...], \"lane_changes\", "
        "\"reference_length_m\", \"max_curvature\", \"max_curvature_rate\", "
        "\"initial_in_domain\", \"goal_covered\"}\n"
        "found: a route and reference path exist. goal_covered: the goal region (or its lanelet) "
        "lies in the frame's projection domain.\n"
        "Exit 0 when every planning problem has a route, 1 otherwise, 2 on input error.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML file")->required();
    cmd->add_option(
        "--config", *config,
        config_help("YAML with route, reference_path and frame sections", "route.yaml"));
    cmd->callback([&action, file, config] {
        action = [file, config] {
            const auto settings =
                curvilinear::load_route_settings(config_file(*config, "route.yaml"));
            const auto scenario = scenario::read_scenario(*file);
            for (const auto& w : scenario.warnings())
                std::cerr << "warning: " << w << "\n";
            bool all = true;
            for (const auto& p : scenario.planning_problems()) {
                const auto r = curvilinear::analyze_route(scenario, p, settings);
                all = all && r.route.found && r.frame.has_value();
                std::cout << report_json(r) << "\n";
            }
            return all ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
