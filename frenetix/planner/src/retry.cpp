#include <algorithm>
#include <sstream>

#include <frenetix/planner/retry.hpp>

namespace frenetix::planner {

RetryConfig RetryConfig::from_config(ConfigNode n) {
    RetryConfig c;
    c.accel_up_fraction = n.real_in("accel_up_fraction", 0.0, 1.0);
    c.lateral_span_m = n.real_in("lateral_span_m", 0.0, 20.0);
    c.lateral_delays_s = n.reals("lateral_delays_s");
    for (double d : c.lateral_delays_s) {
        if (!(d > 0.0 && d < 30.0))
            n.fail("lateral_delays_s", "each delay must be in (0, 30) s");
    }
    c.initial_steering = n.boolean("initial_steering");
    c.goal_search_level_max = n.integer("goal_search_level_max");
    if (c.goal_search_level_max < 0 || c.goal_search_level_max > 8)  // sampling's densest level
        n.fail("goal_search_level_max", "must be 0 (off) or a sampling level up to 8");
    c.hurry_speed_factor = n.real_in("hurry_speed_factor", 0.0, 3.0);
    if (c.hurry_speed_factor > 0.0 && c.hurry_speed_factor <= 1.0)
        n.fail("hurry_speed_factor",
               "must be 0 (off) or above 1 (the regular factors are up to 1)");
    c.goal_dash_accel_fractions = n.reals("goal_dash_accel_fractions");
    for (double f : c.goal_dash_accel_fractions) {
        if (!(f > 0.0 && f <= 1.0))
            n.fail("goal_dash_accel_fractions", "each fraction must be in (0, 1]");
    }
    c.goal_dash_offset_step_m = n.real_in("goal_dash_offset_step_m", 0.05, 5.0);
    c.goal_dash_turns = n.integer("goal_dash_turns");
    if (c.goal_dash_turns < 1 || c.goal_dash_turns > 100)
        n.fail("goal_dash_turns", "must be 1 to 100 turn curvatures a side");
    c.goal_dash_max_steps = n.integer("goal_dash_max_steps");
    if (c.goal_dash_max_steps < 0)
        n.fail("goal_dash_max_steps", "must be 0 (no limit) or a number of KS steps");
    c.yield_hold_s = n.real_in("yield_hold_s", 0.0, 60.0);
    c.yield_brake_fraction = n.real_in("yield_brake_fraction", 0.05, 1.0);
    n.finish();
    return c;
}

namespace {
std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

std::vector<RetryVariant> RetryConfig::variants(const sampling::SamplingConfig& base,
                                                int regular_goal_search_level_max,
                                                bool regular_steered) const {
    std::vector<RetryVariant> out;
    const bool accel = accel_up_fraction > base.accel_up_fraction;
    const bool lateral = lateral_span_m > std::max(-base.d_min, base.d_max);
    auto with_accel = [&](sampling::SamplingConfig c) {
        c.accel_up_fraction = accel_up_fraction;
        return c;
    };
    auto with_lateral = [&](sampling::SamplingConfig c) {
        c.d_min = -lateral_span_m;
        c.d_max = lateral_span_m;
        return c;
    };
    const std::string a = "accel_up_fraction " + number(accel_up_fraction);
    const std::string l = "lateral_span_m " + number(lateral_span_m);
    if (accel)
        out.push_back(
            {a, with_accel(base), false, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
    if (lateral)
        out.push_back(
            {l, with_lateral(base), false, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
    if (accel && lateral)
        out.push_back({a + ", " + l, with_accel(with_lateral(base)), false, std::nullopt,
                       std::nullopt, std::nullopt, std::nullopt});
    if (!lateral_delays_s.empty()) {
        sampling::SamplingConfig c = lateral ? with_lateral(base) : base;
        c.lateral_delays = lateral_delays_s;
        std::string name = "lateral_delays_s";
        for (double d : lateral_delays_s)
            name += " " + number(d);
        out.push_back({lateral ? name + ", " + l : name, c, false, std::nullopt, std::nullopt,
                       std::nullopt, std::nullopt});
    }
    if (initial_steering && !regular_steered)
        out.push_back({"initial_steering", base, true, std::nullopt, std::nullopt, std::nullopt,
                       std::nullopt});
    if (goal_search_level_max > regular_goal_search_level_max) {
        const std::string g = "goal_search_level_max " + std::to_string(goal_search_level_max);
        out.push_back({accel ? a + ", " + g : g, accel ? with_accel(base) : base, false,
                       goal_search_level_max, std::nullopt, std::nullopt, std::nullopt});
    }
    if (hurry_speed_factor > 1.0) {
        const std::string h = "approach_speed_factor " + number(hurry_speed_factor);
        out.push_back({accel ? h + ", " + a : h, accel ? with_accel(base) : base, false,
                       std::nullopt, hurry_speed_factor, std::nullopt, std::nullopt});
    }
    if (!goal_dash_accel_fractions.empty()) {
        const DashGrid grid{goal_dash_accel_fractions, lateral_span_m, goal_dash_offset_step_m,
                            goal_dash_turns, static_cast<std::uint64_t>(goal_dash_max_steps)};
        out.push_back({"goal_dash", base, false, std::nullopt, std::nullopt, grid, std::nullopt});
    }
    if (yield_hold_s > 0.0) {
        out.push_back({"yield_hold_s " + number(yield_hold_s), base, false, std::nullopt,
                       std::nullopt, std::nullopt, EndHold{yield_hold_s, yield_brake_fraction}});
    }
    return out;
}

}  // namespace frenetix::planner
