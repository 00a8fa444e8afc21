#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/judge.hpp>

namespace frenetix::planner {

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

}  // namespace frenetix::planner
