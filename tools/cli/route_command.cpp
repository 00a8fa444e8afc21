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
       << ", \"goal_covered\": " << (r.goal_covered ? "true" : "false")
       << ", \"line\": {\"optimised\": " << (r.line.optimised ? "true" : "false")
       << ", \"free_vertices\": " << r.line.free_vertices
       << ", \"evaluations\": " << r.line.evaluations
       << ", \"result\": " << json_string(r.line.result)
       << ", \"max_offset_m\": " << json_number(r.line.max_offset_m) << "}}";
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
        "\"initial_in_domain\", \"goal_covered\", \"line\": {\"optimised\", \"free_vertices\", "
        "\"evaluations\", \"result\", \"max_offset_m\"}}\n"
        "found: a route and reference path exist. goal_covered: the goal region (or its lanelet) "
        "lies in the frame's projection domain. line: the corner line optimisation "
        "(route.yaml reference_path.line_optimiser) with --corner-line: whether it ran (a tight "
        "corner), how many vertices it could move, NLopt's evaluations and result, the largest "
        "move.\n"
        "Exit 0 when every planning problem has a route, 1 otherwise, 2 on input error.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML file")->required();
    cmd->add_option(
        "--config", *config,
        config_help("YAML with route, reference_path and frame sections", "route.yaml"));
    auto corner_line = std::make_shared<bool>(false);
    cmd->add_flag("--corner-line", *corner_line,
                  "build the reference on the line through tight corners that `plan` also runs "
                  "on (default: the smoothed lane centre lines)");
    cmd->callback([&action, file, config, corner_line] {
        action = [file, config, corner_line] {
            auto settings = curvilinear::load_route_settings(config_file(*config, "route.yaml"));
            settings.reference_path.corner_line = *corner_line;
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
