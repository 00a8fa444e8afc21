#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "check_report.hpp"
#include "commands.hpp"
#include "config_lookup.hpp"

namespace frenetix::cli {

void add_check_command(CLI::App& app, Action& action) {
    auto scenario_file = std::make_shared<std::string>();
    auto solution_file = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "check",
        "Judge a CommonRoad solution file against a scenario by the public checker's rules and "
        "compute its TR1 cost. Every check runs. Prints one JSON object:\n"
        "  {\"valid\", \"reasons\": [...], \"checks\": {\"all_problems_solved\", "
        "\"initial_state\", "
        "\"goal_reached\", \"collision_free\", \"on_road\", \"feasible\"}, \"cost\": {\"TR1\", "
        "\"jerk_lon\", \"steering_rate\", \"distance_obstacles\", \"lane_center\"}}\n"
        "Partial costs are unweighted, TR1 weighted (configs/checker.yaml); null when not "
        "computable. Exit 0 valid, 1 invalid, 2 input error (unreadable file, benchmark ID not "
        "matching the scenario, vehicle model other than KS).");
    cmd->add_option("SCENARIO", *scenario_file, "CommonRoad scenario XML")->required();
    cmd->add_option("SOLUTION", *solution_file, "CommonRoad solution XML")->required();
    cmd->add_option(
        "--config", *config,
        config_help("YAML with tr1 and road sections; vehicles/ beside it", "checker.yaml"));
    cmd->callback([&action, scenario_file, solution_file, config] {
        action = [scenario_file, solution_file, config] {
            const CheckerConfig cfg = load_checker_config(config_file(*config, "checker.yaml"));
            const auto s = scenario::read_scenario(*scenario_file);
            for (const auto& w : s.warnings())
                std::cerr << "warning: " << w << "\n";
            const auto sol = scenario::read_solution(*solution_file);
            const planner::Judgement j =
                planner::judge(s, sol, cfg.vehicles, cfg.road, cfg.weights);
            std::cout << check_json(j) << "\n";
            return j.verdict.valid() ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
