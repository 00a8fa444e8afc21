#include "judge.hpp"

#include <algorithm>
#include <sstream>

#include <frenetix/common/vehicle.hpp>

#include "json.hpp"

namespace frenetix::cli {

Judgement judge(const scenario::Scenario& s, const scenario::Solution& sol,
                const std::filesystem::path& vehicles, const checks::RoadConfig& road,
                const costs::Tr1Weights& weights) {
    Judgement j;
    j.verdict = checks::check_solution(s, sol, vehicles, road);
    j.reasons = j.verdict.reasons;
    for (const auto& pp : sol.problems) {
        const auto veh = load_vehicle(vehicles, pp.vehicle_type);
        const costs::Tr1Cost c = costs::compute_tr1(s, pp.states, veh.width, weights);
        if (!c.computed) {
            j.cost_computed = false;
            j.reasons.push_back("planning problem " + std::to_string(pp.planning_problem_id) +
                                ": TR1 not computable: " + c.reason);
            continue;
        }
        j.cost.jerk_lon += c.jerk_lon;
        j.cost.steering_rate += c.steering_rate;
        j.cost.distance_obstacles += c.distance_obstacles;
        j.cost.lane_center += c.lane_center;
        j.cost.total += c.total;
    }
    return j;
}

std::string verdict_status(const Judgement& j) {
    const auto& v = j.verdict;
    if (v.valid())
        return "solved";
    if (!v.collision_free)
        return "collision";
    if (!v.feasible)
        return "infeasible";
    if (!v.on_road)
        return "off_road";
    return "goal_not_reached";
}

std::string run_json(const RunLine& r, const Judgement& j) {
    std::vector<double> ms = r.cycle_ms;
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    const double median = n == 0 ? 0.0 : n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    std::ostringstream os;
    os << "{\"benchmark_id\": " << json_string(r.benchmark_id)
       << ", \"status\": " << json_string(r.status) << ", \"message\": " << json_string(r.message)
       << ", \"steps\": " << r.steps << ", \"valid\": " << (j.verdict.valid() ? "true" : "false")
       << ", \"cost\": " << cost_json(j) << ", \"min_clearance_m\": "
       << (j.verdict.min_clearance_m ? json_number(*j.verdict.min_clearance_m) : "null")
       << ", \"cycle_ms_median\": " << json_number(median)
       << ", \"cycle_ms_max\": " << json_number(n == 0 ? 0.0 : ms.back())
       << ", \"cycles\": " << r.cycles << ", \"fallbacks\": " << r.fallbacks
       << (r.extra.empty() ? "" : ", " + r.extra) << "}";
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
