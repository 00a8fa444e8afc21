#include "report.hpp"

#include <algorithm>
#include <sstream>

#include <frenetix/checks/collision_kind.hpp>

#include "json.hpp"

namespace frenetix::cli {

std::string run_json(const RunLine& r, const Judgement& j) {
    std::vector<double> ms = r.cycle_ms;
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    const double median = n == 0 ? 0.0 : n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    std::vector<std::uint64_t> work = r.cycle_work;
    std::sort(work.begin(), work.end());
    const std::size_t m = work.size();
    const std::uint64_t work_median = m == 0  ? 0
                                      : m % 2 ? work[m / 2]
                                              : (work[m / 2 - 1] + work[m / 2]) / 2;
    std::ostringstream os;
    os << "{\"benchmark_id\": " << json_string(r.benchmark_id)
       << ", \"status\": " << json_string(r.status) << ", \"message\": " << json_string(r.message)
       << ", \"steps\": " << r.steps << ", \"valid\": " << (j.verdict.valid() ? "true" : "false")
       << ", \"cost\": " << cost_json(j) << ", \"min_clearance_m\": "
       << (j.verdict.min_clearance_m ? json_number(*j.verdict.min_clearance_m) : "null")
       << ", \"cycle_ms_median\": " << json_number(median)
       << ", \"cycle_ms_max\": " << json_number(n == 0 ? 0.0 : ms.back())
       << ", \"cycle_work_median\": " << work_median
       << ", \"cycle_work_max\": " << (m == 0 ? 0 : work.back())
       << ", \"time_limit_hit\": " << (r.time_limit_hit ? "true" : "false")
       << ", \"cycles\": " << r.cycles << ", \"fallbacks\": " << r.fallbacks
       << ", \"over_budget\": " << r.over_budget << ", \"rungs\": {";
    for (std::size_t k = 0; k < planner::kRungCount; ++k) {
        os << (k ? ", " : "") << json_string(std::string(to_string(static_cast<planner::Rung>(k))))
           << ": " << r.rungs[k];
    }
    os << "}" << (r.extra.empty() ? "" : ", " + r.extra) << "}";
    return os.str();
}

void RunLine::add_counts(const planner::ProblemRun& run) {
    cycles += run.cycles;
    fallbacks += run.fallbacks;
    over_budget += run.over_budget;
    cycle_work.insert(cycle_work.end(), run.cycle_work.begin(), run.cycle_work.end());
    for (std::size_t k = 0; k < planner::kRungCount; ++k)
        rungs[k] += run.decided[k];
}

std::string collision_json(const scenario::Scenario& s, const Judgement& j,
                           const scenario::Solution& solution) {
    const auto& hit = j.verdict.first_collision;
    if (!hit)
        return "\"collision\": null";
    std::optional<checks::CollisionKind> kind;
    for (const auto& p : solution.problems) {
        for (const auto& st : p.states) {
            if (st.time == hit->step && !kind)
                kind = checks::classify_collision(s, *hit, st);
        }
    }
    std::ostringstream os;
    os << "\"collision\": {\"obstacle\": " << hit->obstacle_id << ", \"step\": " << hit->step
       << ", \"from_behind\": " << (kind ? (kind->from_behind ? "true" : "false") : "null")
       << ", \"closing_speed_mps\": " << (kind ? json_number(kind->closing_speed_mps) : "null")
       << "}";
    return os.str();
}

std::string goal_miss_json(const Judgement& j) {
    const auto& miss = j.verdict.goal_miss;
    if (!miss)
        return "\"goal_miss\": null";
    const auto& g = miss->gap;
    std::ostringstream os;
    os << "\"goal_miss\": {\"goal_state\": " << miss->goal_state
       << ", \"time_step\": " << miss->time_step << ", \"unmet\": " << json_string(g.names())
       << ", \"time_steps\": " << g.time_steps << ", \"position_m\": " << json_number(g.position_m)
       << ", \"orientation_rad\": " << json_number(g.orientation_rad)
       << ", \"velocity_mps\": " << json_number(g.velocity_mps) << "}";
    return os.str();
}

std::string cost_json(const Judgement& j) {
    auto num = [&](double x) { return j.cost_computed ? json_number(x) : std::string("null"); };
    std::ostringstream os;
    os << "{\"TR1\": " << num(j.cost.total) << ", \"jerk_lon\": " << num(j.cost.jerk_lon)
       << ", \"steering_rate\": " << num(j.cost.steering_rate)
       << ", \"distance_obstacles\": " << num(j.cost.distance_obstacles)
       << ", \"lane_center\": " << num(j.cost.lane_center) << "}";
    return os.str();
}

}  // namespace frenetix::cli
