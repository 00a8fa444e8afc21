#include "plan_report.hpp"

#include <algorithm>
#include <vector>

#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/solution.hpp>

#include "json.hpp"
#include "report.hpp"
#include "svg_render.hpp"

namespace frenetix::cli {

namespace {

/// "runs": every run solve() made, in order, as a JSON array.
std::string runs_json(const std::vector<planner::RunRecord>& runs) {
    std::string out = "[";
    for (const auto& r : runs) {
        out += (out.size() > 1 ? ", " : "") + std::string("{\"approach_speed_factor\": ") +
               json_number(r.approach_speed_factor) + ", \"retry\": " + json_string(r.retry) +
               ", \"continuation\": " + json_string(r.continuation) +
               ", \"longitudinal_jerk_factor\": " + json_number(r.longitudinal_jerk_factor) +
               ", \"status\": " + json_string(r.status) +
               ", \"TR1\": " + (r.tr1 ? json_number(*r.tr1) : std::string("null")) +
               ", \"steps\": " + std::to_string(r.steps) +
               ", \"seconds\": " + json_number(r.seconds) + "}";
    }
    return out + "]";
}

}  // namespace

std::string plan_json(const scenario::Scenario& s, const planner::Solved& best) {
    const planner::ScenarioRun& run = best.run;
    const Judgement& j = best.judgement;
    RunLine line;
    line.benchmark_id = run.solution.benchmark_id();
    line.time_limit_hit = best.time_limit_hit;
    line.status = planner::run_status(run, j);
    for (const auto& p : run.problems) {
        line.cycle_ms.insert(line.cycle_ms.end(), p.cycle_ms.begin(), p.cycle_ms.end());
        line.steps = std::max(line.steps, p.states.size() - 1);
        line.add_counts(p);
        if (!p.message.empty()) {
            line.message += (line.message.empty() ? "" : "; ") + std::string("problem ") +
                            std::to_string(p.planning_problem_id) + ": " + p.message;
        }
    }
    for (const auto& r : j.reasons)
        line.message += (line.message.empty() ? "" : "; ") + r;
    line.extra = "\"approach_speed_factor\": " + json_number(best.approach_speed_factor) +
                 ", \"retry\": " + json_string(best.retry) +
                 ", \"continuation\": " + json_string(best.continuation) +
                 ", \"longitudinal_jerk_factor\": " + json_number(best.longitudinal_jerk_factor) +
                 ", \"runs\": " + runs_json(best.runs) + ", " + collision_json(s, j, run.solution) +
                 ", " + goal_miss_json(j);
    return run_json(line, j);
}

void write_plan_files(const scenario::Scenario& s, const planner::Solved& best,
                      const planner::PlanConfig& cfg, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    scenario::write_solution(best.run.solution, dir / best.run.solution.file_name());
    write_file_atomically(dir / (s.meta().benchmark_id + ".svg"),
                          render_svg(s, &best.run.solution, 0, cfg.vehicles));
}

}  // namespace frenetix::cli
