// `frenetix plan`: one scenario in, a CommonRoad solution, its picture and a JSON line out.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "json.hpp"
#include "judge.hpp"
#include "plan_setup.hpp"
#include "svg_render.hpp"

namespace frenetix::cli {

namespace {

double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The run's status, or the first failed rule of the checker when the run itself ended well.
std::string status_of(const planner::ScenarioRun& run, const Judgement& j) {
    for (const auto& p : run.problems) {
        if (p.status != planner::RunStatus::goal_reached)
            return planner::to_string(p.status);
    }
    const auto& v = j.verdict;
    if (v.valid())
        return "solved";
    if (!v.collision_free)
        return "collision";
    if (!v.feasible)
        return "infeasible";
    if (!v.on_road)
        return "off_road";
    if (!v.goal_reached || !v.all_problems_solved)
        return "goal_not_reached";
    return "invalid";
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>(FRENETIX_CONFIG_DIR "/planner.yaml");
    auto threads = std::make_shared<int>(0);
    CLI::App* cmd = app.add_subcommand(
        "plan",
        "Plan every planning problem of a scenario with the receding-horizon Frenet planner, "
        "write DIR/solution_<benchmark_id>.xml and DIR/<scenario_id>.svg, judge the solution "
        "with the checker and print one JSON line:\n"
        "  {\"benchmark_id\", \"status\", \"message\", \"steps\", \"valid\", \"cost\": {\"TR1\", "
        "\"jerk_lon\", \"steering_rate\", \"distance_obstacles\", \"lane_center\"}, "
        "\"cycle_ms_median\", \"cycle_ms_max\", \"cycles\", \"fallbacks\"}\n"
        "status: solved, collision, infeasible, off_road, goal_not_reached, no_route, "
        "time_limit, stuck. Exit 0 when the solution is valid, 1 when not, 2 on input error.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML")->required();
    cmd->add_option("--out", *out, "output folder (created)")->required();
    cmd->add_option("--config", *config,
                    "planner YAML; route.yaml, checker.yaml and vehicles/ are read from its folder")
        ->capture_default_str();
    cmd->add_option("--threads", *threads, "evaluator threads (default: the config's)");
    cmd->callback([&action, file, out, config, threads] {
        action = [file, out, config, threads] {
            const PlanConfig cfg = load_plan_config(*config, *threads);
            const auto s = scenario::read_scenario(*file);
            for (const auto& w : s.warnings())
                std::cerr << "warning: " << w << "\n";
            if (s.planning_problems().empty())
                throw std::invalid_argument(s.origin() + ": the scenario has no planning problem");
            const planner::ScenarioRun run = planner::plan_scenario(s, cfg.setup);
            const std::filesystem::path dir(*out);
            std::filesystem::create_directories(dir);
            scenario::write_solution(run.solution, dir / run.solution.file_name());
            const Judgement j = judge(s, run.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
            write_file_atomically(dir / (s.meta().benchmark_id + ".svg"),
                                  render_svg(s, &run.solution, 0, cfg.vehicles));
            std::vector<double> ms;
            std::size_t steps = 0, fallbacks = 0, cycles = 0;
            std::string message;
            for (const auto& p : run.problems) {
                ms.insert(ms.end(), p.cycle_ms.begin(), p.cycle_ms.end());
                steps = std::max(steps, p.states.size() - 1);
                fallbacks += p.fallbacks;
                cycles += p.cycles;
                if (!p.message.empty()) {
                    message += (message.empty() ? "" : "; ") + std::string("problem ") +
                               std::to_string(p.planning_problem_id) + ": " + p.message;
                }
            }
            for (const auto& r : j.reasons)
                message += (message.empty() ? "" : "; ") + r;
            std::ostringstream os;
            os << "{\"benchmark_id\": " << json_string(run.solution.benchmark_id())
               << ", \"status\": " << json_string(status_of(run, j))
               << ", \"message\": " << json_string(message) << ", \"steps\": " << steps
               << ", \"valid\": " << (j.verdict.valid() ? "true" : "false")
               << ", \"cost\": " << cost_json(j)
               << ", \"cycle_ms_median\": " << json_number(median(ms))
               << ", \"cycle_ms_max\": "
               << json_number(ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()))
               << ", \"cycles\": " << cycles << ", \"fallbacks\": " << fallbacks << "}";
            std::cout << os.str() << std::endl;
            return j.verdict.valid() ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
