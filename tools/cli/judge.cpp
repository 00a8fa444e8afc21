#include <sstream>

#include <frenetix/common/vehicle.hpp>

#include "json.hpp"
#include "judge.hpp"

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
