// `frenetix plan`: one scenario in, a CommonRoad solution, its picture and a JSON line out.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "plan_report.hpp"

namespace frenetix::cli {

namespace {

/// `frenetix plan`: solve, write the solution and picture, print the JSON line; the exit code.
int plan_and_report(const std::string& file, const std::string& out, const std::string& config,
                    int threads, double time_limit) {
    const planner::PlanConfig cfg =
        planner::load_plan_config(config_file(config, "planner.yaml"), threads);
    const auto s = scenario::read_scenario(file);
    for (const auto& w : s.warnings())
        std::cerr << "warning: " << w << "\n";
    const planner::Solved best = planner::solve(
        s, cfg, time_limit >= 0.0 ? std::optional<double>(time_limit) : std::nullopt);
    write_plan_files(s, best, cfg, out);
    std::cout << plan_json(s, best) << std::endl;
    return best.judgement.verdict.valid() ? kExitOk : kExitFailure;
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    auto threads = std::make_shared<int>(0);
    auto time_limit = std::make_shared<double>(-1.0);
    CLI::App* cmd = app.add_subcommand(
        "plan",
        "Plan every planning problem of a scenario with the receding-horizon Frenet planner, "
        "write DIR/solution_<benchmark_id>.xml and DIR/<scenario_id>.svg, judge the solution "
        "with the checker and print one JSON line:\n"
        "  {\"benchmark_id\", \"status\", \"message\", \"steps\", \"valid\", \"cost\": {\"TR1\", "
        "\"jerk_lon\", \"steering_rate\", \"distance_obstacles\", \"lane_center\"}, "
        "\"min_clearance_m\", \"cycle_ms_median\", \"cycle_ms_max\", \"cycles\", \"fallbacks\", "
        "\"over_budget\", \"rungs\": {\"sampling\", \"densified\", \"reduced_margin\", "
        "\"relaxed\", \"emergency\", \"manoeuvre\", \"previous_plan\", \"brake\"}, "
        "\"approach_speed_factor\", \"retry\", \"continuation\", \"longitudinal_jerk_factor\", "
        "\"runs\": [{\"approach_speed_factor\", \"retry\", \"continuation\", "
        "\"longitudinal_jerk_factor\", \"status\", \"TR1\", \"steps\", \"seconds\"}], "
        "\"collision\", \"goal_miss\"}\n"
        "goal_miss: null when the goal is reached, else the state nearest to a goal state and by "
        "how much it misses it: {\"goal_state\", \"time_step\", \"unmet\", \"time_steps\", "
        "\"position_m\", \"orientation_rad\", \"velocity_mps\"}.\n"
        "rungs: cycles decided by each rung of the fallback ladder.\n"
        "The loop runs once per loop.approach_speed_factors entry, for each "
        "loop.longitudinal_jerk_factors entry (costs.longitudinal_jerk times it), for each "
        "route.continuations entry whose route differs (goals without a position: straightest, "
        "longest, rightmost, leftmost); the valid solution with the lowest TR1 is kept (cycle "
        "figures are its run's). "
        "When none is valid, the retry section's sampling variants run in turn until one is "
        "(retry names it; \"none\").\n"
        "status: solved, collision, infeasible, off_road, goal_not_reached, no_route, "
        "time_limit. Exit 0 when the solution is valid, 1 when not, 2 on input error.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML")->required();
    cmd->add_option("--out", *out, "output folder (created)")->required();
    cmd->add_option("--config", *config,
                    config_help("planner YAML; route.yaml, checker.yaml and vehicles/ are read "
                                "from its folder",
                                "planner.yaml"));
    cmd->add_option("--threads", *threads, "evaluator threads (default: the config's)");
    cmd->add_option("--time-limit", *time_limit,
                    "wall-time seconds for the whole scenario: no further run starts after it, a "
                    "run reaching it ends (status time_limit) and the best solution so far is "
                    "written");
    cmd->callback([&action, file, out, config, threads, time_limit] {
        action = [file, out, config, threads, time_limit] {
            return plan_and_report(*file, *out, *config, *threads, *time_limit);
        };
    });
}

}  // namespace frenetix::cli
