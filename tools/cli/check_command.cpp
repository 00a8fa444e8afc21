#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "json.hpp"
#include "report.hpp"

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
            const std::filesystem::path config_path = config_file(*config, "checker.yaml");
            ConfigNode root = ConfigNode::load_file(config_path);
            const costs::Tr1Weights weights = costs::Tr1Weights::from_config(root.child("tr1"));
            const checks::RoadConfig road = checks::RoadConfig::from_config(root.child("road"));
            root.finish();
            const auto s = scenario::read_scenario(*scenario_file);
            for (const auto& w : s.warnings())
                std::cerr << "warning: " << w << "\n";
            const auto sol = scenario::read_solution(*solution_file);
            const std::filesystem::path vehicles = config_path.parent_path() / "vehicles";
            const Judgement j = planner::judge(s, sol, vehicles, road, weights);
            const checks::SolutionVerdict& v = j.verdict;
            auto b = [](bool x) { return x ? "true" : "false"; };
            std::ostringstream os;
            os << "{\"valid\": " << b(v.valid()) << ", \"reasons\": [";
            for (std::size_t i = 0; i < j.reasons.size(); ++i)
                os << (i ? ", " : "") << json_string(j.reasons[i]);
            os << "], \"checks\": {\"all_problems_solved\": " << b(v.all_problems_solved)
               << ", \"initial_state\": " << b(v.initial_state)
               << ", \"goal_reached\": " << b(v.goal_reached)
               << ", \"collision_free\": " << b(v.collision_free)
               << ", \"on_road\": " << b(v.on_road) << ", \"feasible\": " << b(v.feasible)
               << "}, \"cost\": " << cost_json(j) << "}";
            std::cout << os.str() << "\n";
            return v.valid() ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
