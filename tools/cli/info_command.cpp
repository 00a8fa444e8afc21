#include <iostream>
#include <memory>
#include <string>

#include <frenetix/scenario/summary.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "json.hpp"

namespace frenetix::cli {

void add_info_command(CLI::App& app, Action& action) {
    auto file = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "info",
        "Load a CommonRoad scenario (2018b or 2020a) and print one JSON object with its benchmark "
        "ID, format version, time step and element counts:\n"
        "  {\"benchmark_id\", \"format_version\", \"dt\", \"lanelets\", \"dynamic_obstacles\", "
        "\"static_obstacles\", \"planning_problems\"}\n"
        "Exit 0 on success; exit 2 with the error (file, line, element) on stderr for bad input.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML file")->required();
    cmd->callback([&action, file] {
        action = [file] {
            const auto scenario = scenario::read_scenario(*file);
            for (const auto& w : scenario.warnings()) {
                std::cerr << "warning: " << w << "\n";
            }
            const auto s = scenario::summarize(scenario);
            std::cout << "{\"benchmark_id\": " << json_string(s.benchmark_id)
                      << ", \"format_version\": " << json_string(s.format_version)
                      << ", \"dt\": " << json_number(s.dt) << ", \"lanelets\": " << s.lanelets
                      << ", \"dynamic_obstacles\": " << s.dynamic_obstacles
                      << ", \"static_obstacles\": " << s.static_obstacles
                      << ", \"planning_problems\": " << s.planning_problems << "}\n";
            return kExitOk;
        };
    });
}

}  // namespace frenetix::cli
