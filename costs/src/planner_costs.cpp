#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/costs/planner_costs.hpp>

namespace frenetix::costs {

namespace {
// commonroad_dc partial_cost_functions.py distance_to_obstacles: lane band and decay.
constexpr double kLaneBand = 2.8;
constexpr double kDecay = 0.2;

bool within_horizon(double t, double horizon) {
    return t >= 0.0 && t <= horizon;
}
}  // namespace

CostWeights CostWeights::from_config(ConfigNode n) {
    CostWeights w;
    w.lateral_jerk = n.real_in("lateral_jerk", 0.0, 1e6);
    w.longitudinal_jerk = n.real_in("longitudinal_jerk", 0.0, 1e6);
    w.velocity_offset = n.real_in("velocity_offset", 0.0, 1e6);
    w.distance_to_reference_path = n.real_in("distance_to_reference_path", 0.0, 1e6);
    w.orientation_offset = n.real_in("orientation_offset", 0.0, 1e6);
    w.acceleration = n.real_in("acceleration", 0.0, 1e6);
    w.distance_to_obstacles = n.real_in("distance_to_obstacles", 0.0, 1e6);
    w.goal_miss = n.real_in("goal_miss", 0.0, 1e6);
    w.goal_miss_beyond_horizon = n.real_in("goal_miss_beyond_horizon", 0.0, 1e6);
    n.finish();
    return w;
}

void ObstaclesAlongPlan::add_step(std::span<const FrenetObstacle> obstacles) {
    const auto first = static_cast<std::ptrdiff_t>(items_.size());
    items_.insert(items_.end(), obstacles.begin(), obstacles.end());
    std::sort(items_.begin() + first, items_.end(),
              [](const FrenetObstacle& a, const FrenetObstacle& b) { return a.s < b.s; });
    offsets_.push_back(static_cast<std::uint32_t>(items_.size()));
}

double squared_sum(std::span<const double> x, double dt) {
    double sum = 0.0;
    for (const double e : x)
        sum += e * e;
    return dt * sum;
}

double velocity_offset(std::span<const double> v, double desired, double dt) {
    double sum = 0.0;
    for (const double e : v)
        sum += (e - desired) * (e - desired);
    return dt * sum;
}

double distance_to_obstacles(const ObstaclesAlongPlan& obstacles, std::span<const double> s,
                             std::span<const double> d, double gap_offset, double dt) {
    const std::size_t n = std::min({s.size(), d.size(), obstacles.steps()});
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const FrenetObstacle& o : obstacles.at(i)) {  // by ascending s
            if (o.s > s[i] && std::abs(o.d - d[i]) < kLaneBand) {
                nearest = o.s - s[i];
                break;
            }
        }
        if (std::isfinite(nearest))
            sum += std::exp(-kDecay * (nearest - gap_offset));
    }
    return dt * sum;
}

double goal_short_by(const GoalWindow& g, double horizon, double s_at_late) {
    return within_horizon(g.t_late, horizon) ? std::max(0.0, g.s_lo - s_at_late) : 0.0;
}

double goal_short_by_beyond(const GoalWindow& g, double horizon, double s_at_late) {
    return g.t_late > horizon ? std::max(0.0, g.s_lo - s_at_late) : 0.0;
}

double goal_past_by(const GoalWindow& g, double horizon, double s_at_early) {
    return within_horizon(g.t_early, horizon) ? std::max(0.0, s_at_early - g.s_hi) : 0.0;
}

CostBreakdown evaluate_costs(const CostWeights& w, const CostInputs& in) {
    CostBreakdown c;
    c.lateral_jerk = in.lateral_jerk_integral;
    c.longitudinal_jerk = in.longitudinal_jerk_integral;
    c.velocity_offset = velocity_offset(in.v, in.desired_speed, in.dt);
    c.distance_to_reference_path = squared_sum(in.d, in.dt);
    c.orientation_offset = squared_sum(in.heading_offset, in.dt);
    c.acceleration = squared_sum(in.a, in.dt);
    // Fixed summation order: the total is bit-identical wherever it is computed.
    c.total = w.lateral_jerk * c.lateral_jerk + w.longitudinal_jerk * c.longitudinal_jerk +
              w.velocity_offset * c.velocity_offset +
              w.distance_to_reference_path * c.distance_to_reference_path +
              w.orientation_offset * c.orientation_offset + w.acceleration * c.acceleration;
    if (w.distance_to_obstacles > 0.0 && in.obstacles != nullptr) {
        c.distance_to_obstacles =
            distance_to_obstacles(*in.obstacles, in.s_centre, in.d, in.gap_offset, in.dt);
        c.total += w.distance_to_obstacles * c.distance_to_obstacles;
    }
    c.goal_short_by = goal_short_by(in.goal, in.horizon, in.s_at_late);
    c.goal_past_by = goal_past_by(in.goal, in.horizon, in.s_at_early);
    c.total += w.goal_miss * c.goal_short_by * c.goal_short_by;
    c.total += w.goal_miss * c.goal_past_by * c.goal_past_by;
    c.goal_short_by_beyond = goal_short_by_beyond(in.goal, in.horizon, in.s_at_late);
    c.total += w.goal_miss_beyond_horizon * c.goal_short_by_beyond * c.goal_short_by_beyond;
    return c;
}

}  // namespace frenetix::costs
