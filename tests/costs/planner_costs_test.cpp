#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/costs/planner_costs.hpp>

namespace frenetix::costs {
namespace {

TEST(PlannerCosts, HandValuesAndWeightedSum) {
    const std::vector<double> v{10.0, 12.0, 14.0}, a{1.0, 0.0, -1.0}, d{0.5, 0.0, -0.5},
        h{0.1, 0.0, 0.2};
    CostInputs in;
    in.lateral_jerk_integral = 2.0;
    in.longitudinal_jerk_integral = 3.0;
    in.v = v;
    in.a = a;
    in.d = d;
    in.heading_offset = h;
    in.desired_speed = 12.0;
    CostWeights w{1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0, 0.0, 0.0};
    const CostBreakdown c = evaluate_costs(w, in);
    EXPECT_DOUBLE_EQ(c.lateral_jerk, 2.0);
    EXPECT_DOUBLE_EQ(c.longitudinal_jerk, 3.0);
    EXPECT_NEAR(c.velocity_offset, 0.1 * (4.0 + 0.0 + 4.0), 1e-15);
    EXPECT_NEAR(c.distance_to_reference_path, 0.1 * 0.5, 1e-15);
    EXPECT_NEAR(c.orientation_offset, 0.1 * 0.05, 1e-15);
    EXPECT_NEAR(c.acceleration, 0.1 * 2.0, 1e-15);
    EXPECT_NEAR(c.total, 2.0 + 30.0 + 80.0 + 50.0 + 50.0 + 20000.0, 1e-9);
}

TEST(PlannerCosts, ConfigRequiresEveryWeight) {
    ConfigNode n = ConfigNode::load_text("lateral_jerk: 1\n", "c.yaml");
    EXPECT_THROW((void)CostWeights::from_config(std::move(n)), ConfigError);
    ConfigNode neg = ConfigNode::load_text(
        "lateral_jerk: -1\nlongitudinal_jerk: 0\nvelocity_offset: 0\ndistance_to_reference_path: "
        "0\n"
        "orientation_offset: 0\nacceleration: 0\ndistance_to_obstacles: 0\ngoal_miss: 0\n"
        "goal_miss_beyond_horizon: 0\n",
        "c.yaml");
    EXPECT_THROW((void)CostWeights::from_config(std::move(neg)), ConfigError);
}

TEST(PlannerCosts, DistanceToObstaclesCountsTheNearestAheadInTheBand) {
    ObstaclesAlongPlan table;
    // Step 0: one ahead at 20 m, one nearer but behind, one nearer but 2.8 m aside (not counted:
    // the band is open), one ahead at 12 m 2.7 m aside (counted: the nearest).
    const std::vector<FrenetObstacle> step0{{120.0, 0.0}, {95.0, 0.0}, {105.0, 2.8}, {112.0, -2.7}};
    // Step 1: nothing ahead.
    const std::vector<FrenetObstacle> step1{{90.0, 0.0}};
    // Step 2: none at all.
    table.add_step(step0);
    table.add_step(step1);
    table.add_step({});
    const std::vector<double> s{100.0, 101.0, 102.0}, d{0.0, 0.0, 0.0};
    const double gap_offset = 1.674 / 2.5;
    const double want = 0.1 * std::exp(-0.2 * (12.0 - gap_offset));
    EXPECT_NEAR(distance_to_obstacles(table, s, d, gap_offset, 0.1), want, 1e-15);
}

TEST(PlannerCosts, DistanceToObstaclesGrowsWhenCloserAndStopsAtTheTable) {
    ObstaclesAlongPlan table;
    const std::vector<FrenetObstacle> one{{50.0, 0.5}};
    table.add_step(one);
    table.add_step(one);
    const std::vector<double> d{0.0, 0.0, 0.0};
    const double far =
        distance_to_obstacles(table, std::vector<double>{10.0, 10.0, 10.0}, d, 0.0, 0.1);
    const double near =
        distance_to_obstacles(table, std::vector<double>{40.0, 40.0, 40.0}, d, 0.0, 0.1);
    EXPECT_NEAR(far, 0.1 * 2 * std::exp(-0.2 * 40.0), 1e-15);  // two table steps, not three
    EXPECT_NEAR(near, 0.1 * 2 * std::exp(-0.2 * 10.0), 1e-15);
    EXPECT_GT(near, far);
    table.clear();
    EXPECT_EQ(table.steps(), 0U);
    EXPECT_EQ(distance_to_obstacles(table, std::vector<double>{40.0}, d, 0.0, 0.1), 0.0);
}

TEST(PlannerCosts, GoalWindowCountsMetresMissedOnlyWithinTheHorizon) {
    const GoalWindow g{100.0, 120.0, 1.0, 2.5};
    EXPECT_DOUBLE_EQ(goal_short_by(g, 3.0, 96.5), 3.5);
    EXPECT_DOUBLE_EQ(goal_short_by(g, 3.0, 101.0), 0.0);
    EXPECT_DOUBLE_EQ(goal_short_by(g, 2.0, 96.5), 0.0);  // t_late beyond the horizon
    EXPECT_DOUBLE_EQ(goal_past_by(g, 3.0, 124.0), 4.0);
    EXPECT_DOUBLE_EQ(goal_past_by(g, 3.0, 119.0), 0.0);
    EXPECT_DOUBLE_EQ(goal_past_by(GoalWindow{}, 3.0, 1e9), 0.0);  // the default checks nothing
    EXPECT_DOUBLE_EQ(goal_short_by(GoalWindow{}, 3.0, -1e9), 0.0);
    // Beyond the horizon the other term counts, and only there.
    EXPECT_DOUBLE_EQ(goal_short_by_beyond(g, 2.0, 96.5), 3.5);
    EXPECT_DOUBLE_EQ(goal_short_by_beyond(g, 2.0, 100.5), 0.0);
    EXPECT_DOUBLE_EQ(goal_short_by_beyond(g, 3.0, 96.5), 0.0);  // within: goal_short_by's
    EXPECT_DOUBLE_EQ(goal_short_by_beyond(GoalWindow{}, 3.0, -1e9), 0.0);
}

TEST(PlannerCosts, TotalAddsTheObstacleAndGoalTermsWithTheirWeights) {
    const std::vector<double> v{10.0, 10.0}, zero{0.0, 0.0}, s{100.0, 101.0};
    ObstaclesAlongPlan table;
    const std::vector<FrenetObstacle> ahead{{110.0, 0.0}};
    table.add_step(ahead);
    table.add_step(ahead);
    CostInputs in;
    in.v = v;
    in.a = zero;
    in.d = zero;
    in.heading_offset = zero;
    in.desired_speed = 10.0;
    in.obstacles = &table;
    in.s_centre = s;
    in.goal = GoalWindow{200.0, 300.0, 0.05, 0.1};
    in.horizon = 0.1;
    in.s_at_late = 198.0;   // 2 m short
    in.s_at_early = 301.0;  // 1 m past
    CostWeights w{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 7.0, 3.0, 0.5};
    const CostBreakdown c = evaluate_costs(w, in);
    const double d_term = 0.1 * (std::exp(-0.2 * 10.0) + std::exp(-0.2 * 9.0));
    EXPECT_NEAR(c.distance_to_obstacles, d_term, 1e-15);
    EXPECT_DOUBLE_EQ(c.goal_short_by, 2.0);
    EXPECT_DOUBLE_EQ(c.goal_past_by, 1.0);
    EXPECT_NEAR(c.total, 7.0 * d_term + 3.0 * 4.0 + 3.0 * 1.0, 1e-12);
    // Weight 0 or no table: the obstacle term is not evaluated.
    w.distance_to_obstacles = 0.0;
    EXPECT_EQ(evaluate_costs(w, in).distance_to_obstacles, 0.0);
    w.distance_to_obstacles = 7.0;
    in.obstacles = nullptr;
    EXPECT_NEAR(evaluate_costs(w, in).total, 15.0, 1e-12);
    // A deadline 20 s out, reached 6 m short at the end speed: 0.5 * 6^2 beyond the horizon,
    // nothing from the in-horizon goal terms.
    in.goal = GoalWindow{200.0, 300.0, -1.0, 20.0};
    in.s_at_late = 194.0;
    const CostBreakdown far = evaluate_costs(w, in);
    EXPECT_DOUBLE_EQ(far.goal_short_by, 0.0);
    EXPECT_DOUBLE_EQ(far.goal_short_by_beyond, 6.0);
    EXPECT_NEAR(far.total, 0.5 * 36.0, 1e-12);
}

}  // namespace
}  // namespace frenetix::costs
