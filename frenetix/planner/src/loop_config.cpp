#include <algorithm>

#include <frenetix/planner/loop_config.hpp>

namespace frenetix::planner {

bool LoopConfig::steered(double f) const {
    return std::find(initial_steering_factors.begin(), initial_steering_factors.end(), f) !=
           initial_steering_factors.end();
}

LoopConfig LoopConfig::from_config(ConfigNode n) {
    LoopConfig c;
    c.replan_every_steps = n.integer("replan_every_steps");
    c.safety_margin_m = n.real_in("safety_margin_m", 0.0, 5.0);
    c.last_resort_margins_m = n.reals("last_resort_margins_m");
    for (double m : c.last_resort_margins_m) {
        if (!(m >= 0.0 && m < c.safety_margin_m))
            n.fail("last_resort_margins_m", "each margin must be in [0, safety_margin_m)");
    }
    c.steering_rate_factor = n.real_in("steering_rate_factor", 0.1, 100.0);
    c.relaxed_steering_rate_factor = n.real_in("relaxed_steering_rate_factor", 0.0, 100.0);
    c.goal_search_level_max = n.integer("goal_search_level_max");
    c.emergency_decelerations = n.reals("emergency_decelerations");
    for (double v : c.emergency_decelerations) {
        if (!(v > 0.0 && v <= 1.0))
            n.fail("emergency_decelerations", "fractions of a_max must be in (0, 1]");
    }
    c.manoeuvre_accelerations = n.reals("manoeuvre_accelerations");
    for (double a : c.manoeuvre_accelerations) {
        if (!(a >= -1.0 && a <= 1.0))
            n.fail("manoeuvre_accelerations", "fractions of a_max must be in [-1, 1]");
    }
    c.manoeuvre_steering_angles = n.integer("manoeuvre_steering_angles");
    if (c.manoeuvre_steering_angles < 0)
        n.fail("manoeuvre_steering_angles", "must be >= 0");
    c.default_speed_mps = n.real_in("default_speed_mps", 0.0, 100.0);
    c.goal_time_margin_s = n.real_in("goal_time_margin_s", 0.0, 100.0);
    c.approach_speed_factors = n.reals("approach_speed_factors");
    if (c.approach_speed_factors.empty())
        n.fail("approach_speed_factors", "at least one factor");
    for (double f : c.approach_speed_factors) {
        if (!(f >= 0.0 && f <= 1.0))
            n.fail("approach_speed_factors", "each factor must be in [0, 1]");
    }
    c.approach_speed_factor = c.approach_speed_factors.front();
    c.longitudinal_jerk_factors = n.reals("longitudinal_jerk_factors");
    if (c.longitudinal_jerk_factors.empty())
        n.fail("longitudinal_jerk_factors", "at least one factor");
    for (double f : c.longitudinal_jerk_factors) {
        if (!(f > 0.0 && f <= 100.0))
            n.fail("longitudinal_jerk_factors", "each factor must be in (0, 100]");
    }
    c.initial_steering_factors = n.reals("initial_steering_factors");
    for (double f : c.initial_steering_factors) {
        if (std::find(c.approach_speed_factors.begin(), c.approach_speed_factors.end(), f) ==
            c.approach_speed_factors.end())
            n.fail("initial_steering_factors", "each must be one of approach_speed_factors");
    }
    c.initial_steering_from_reference = c.steered(c.approach_speed_factor);
    c.goal_position_margin_m = n.real_in("goal_position_margin_m", 0.0, 100.0);
    c.max_extra_steps = n.integer("max_extra_steps");
    c.wall_time_limit_s = n.real_in("wall_time_limit_s", 0.0, 1e6);
    if (n.has("cycle_budget_ms"))
        n.fail("cycle_budget_ms", "replaced by cycle_budget_work (work units, not milliseconds)");
    const int budget = n.integer("cycle_budget_work");
    if (budget < 0)
        n.fail("cycle_budget_work", "must be >= 0 (0: no budget)");
    c.cycle_budget_work = static_cast<std::uint64_t>(budget);
    c.selection_batch = n.integer("selection_batch");
    if (c.selection_batch < 1)
        n.fail("selection_batch", "must be at least 1");
    c.obstacle_band_m = n.real_in("obstacle_band_m", 0.0, 100.0);
    c.steps_without_goal_time = n.integer("steps_without_goal_time");
    if (c.steps_without_goal_time < 1)
        n.fail("steps_without_goal_time", "must be at least 1");
    c.reach_margin_m = n.real_in("reach_margin_m", 0.0, 1000.0);
    n.finish();
    if (c.replan_every_steps < 1)
        n.fail("replan_every_steps", "must be >= 1");
    if (c.max_extra_steps < 0)
        n.fail("max_extra_steps", "must be >= 0");
    return c;
}

}  // namespace frenetix::planner
