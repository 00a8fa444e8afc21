// Why a trajectory misses its goal: each criterion's gap worked out by hand, and the nearest
// state chosen by the fewest unmet criteria, then the position gap.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/goal_miss.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

using scenario::Circle;
using scenario::GoalRegion;
using scenario::GoalState;
using scenario::RealRange;
using scenario::Rectangle;
using scenario::StepRange;

const scenario::Scenario& fixture() {
    static const auto s = scenario::read_scenario_from_string(test::small_scenario_xml());
    return s;
}

/// Steps 20-30, heading within [-0.2, 0.2], 5-10 m/s, in a 10 m x 4 m box centred on (100, 0).
GoalState goal() {
    GoalState g;
    g.time = StepRange::between(20, 30);
    g.orientation = RealRange::between(-0.2, 0.2);
    g.velocity = RealRange::between(5.0, 10.0);
    g.position = GoalRegion{{}, {Rectangle{10.0, 4.0, {100.0, 0.0}, 0.0}}, {}};
    return g;
}

TEST(GoalMiss, EachCriterionsGapByHand) {
    const auto& s = fixture();
    const GoalState g = goal();
    // Inside every interval and the box: nothing unmet.
    const GoalGap met = goal_gap({{104.0, 1.0}, 0.1, 7.0, 25}, g, s);
    EXPECT_EQ(met.unmet(), 0);
    EXPECT_EQ(met.names(), "");
    // 12 steps early, 3 m behind the box's back (x = 95), 0.5 rad left of it, 2 m/s too slow.
    const GoalGap early = goal_gap({{92.0, 0.0}, 0.7, 3.0, 8}, g, s);
    EXPECT_EQ(early.time_steps, -12);
    EXPECT_NEAR(early.position_m, 3.0, 1e-12);
    EXPECT_NEAR(early.orientation_rad, 0.5, 1e-12);
    EXPECT_NEAR(early.velocity_mps, -2.0, 1e-12);
    EXPECT_EQ(early.unmet(), 4);
    EXPECT_EQ(early.names(), "time,position,orientation,velocity");
    // 5 steps late, past the box's corner (105, 2) by (3, 4): 5 m; heading pi - 0.1 is pi - 0.3
    // past the interval's end (through pi to its start would be 3.04); 2.5 m/s too fast.
    const GoalGap late = goal_gap({{108.0, 6.0}, kPi - 0.1, 12.5, 35}, g, s);
    EXPECT_EQ(late.time_steps, 5);
    EXPECT_NEAR(late.position_m, 5.0, 1e-12);
    EXPECT_NEAR(late.orientation_rad, kPi - 0.3, 1e-12);
    EXPECT_NEAR(late.velocity_mps, 2.5, 1e-12);
    // Heading -3.0 wraps: 3.0 - 0.2 = 2.8 past the interval's start one way, 2 pi - 3.2 the other.
    EXPECT_NEAR(goal_gap({{100.0, 0.0}, -3.0, 7.0, 25}, g, s).orientation_rad, 2.8, 1e-12);
    EXPECT_NEAR(goal_gap({{100.0, 0.0}, 3.0, 7.0, 25}, g, s).orientation_rad, 2.8, 1e-12);
    // A circle and a lanelet: the nearest of them (lanelet 2: x in [50, 100], |y| <= 1.75).
    GoalState two = goal();
    two.position = GoalRegion{{}, {Circle{2.0, {200.0, 0.0}}}, {2}};
    EXPECT_NEAR(goal_gap({{190.0, 0.0}, 0.0, 7.0, 25}, two, s).position_m, 8.0, 1e-12);
    EXPECT_NEAR(goal_gap({{110.0, 0.0}, 0.0, 7.0, 25}, two, s).position_m, 10.0, 1e-12);
    EXPECT_NEAR(goal_gap({{75.0, 5.75}, 0.0, 7.0, 25}, two, s).position_m, 4.0, 1e-12);
    // Not finite: infinitely far.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const GoalGap bad = goal_gap({{nan, 0.0}, nan, nan, 25}, g, s);
    EXPECT_TRUE(std::isinf(bad.position_m));
    EXPECT_TRUE(std::isinf(bad.orientation_rad));
    EXPECT_TRUE(std::isinf(bad.velocity_mps));
    // Absent criteria are met.
    GoalState only_time;
    only_time.time = StepRange::between(20, 30);
    EXPECT_EQ(goal_gap({{nan, nan}, nan, nan, 25}, only_time, s).unmet(), 0);
}

TEST(GoalMiss, TheNearestStateHasFewestUnmetCriteriaThenTheSmallestPositionGap) {
    const auto& s = fixture();
    scenario::PlanningProblem p;
    p.goal_states = {goal()};
    // Driving east at 7 m/s along y = 0, at x = 60 + 0.7 k from step 0: at step 30 at x = 81,
    // 14 m short of the box's back; it enters the box (x = 95) at step 50, 20 steps late.
    std::vector<GoalQuery> drive;
    for (int k = 0; k <= 60; ++k)
        drive.push_back({{60.0 + 0.7 * k, 0.0}, 0.0, 7.0, k});
    const auto miss = nearest_goal_miss(drive, p, s);
    ASSERT_TRUE(miss.has_value());
    EXPECT_EQ(miss->goal_state, 0);
    // One criterion unmet either way: in time at step 30 (14 m short) or in place at step 50
    // (20 steps late); the position gap ranks first, so the in-place state wins (0 m).
    EXPECT_EQ(miss->time_step, 50);
    EXPECT_EQ(miss->gap.time_steps, 20);
    EXPECT_EQ(miss->gap.position_m, 0.0);
    EXPECT_EQ(miss->gap.names(), "time");
    // Slower (5.5 m/s) and headed 0.3 rad past the interval: never in place in time; the
    // nearest is its last state in time, step 30 at x = 76.5, 18.5 m short of the box.
    std::vector<GoalQuery> slow;
    for (int k = 0; k <= 30; ++k)
        slow.push_back({{60.0 + 0.55 * k, 0.0}, 0.5, 5.5, k});
    const auto late = nearest_goal_miss(slow, p, s);
    ASSERT_TRUE(late.has_value());
    EXPECT_EQ(late->time_step, 30);
    EXPECT_NEAR(late->gap.position_m, 18.5, 1e-9);
    EXPECT_EQ(late->gap.names(), "position,orientation");
    // Nothing to be near: no states, or no goal states.
    EXPECT_FALSE(nearest_goal_miss({}, p, s).has_value());
    EXPECT_FALSE(nearest_goal_miss(drive, scenario::PlanningProblem{}, s).has_value());
}

}  // namespace
}  // namespace frenetix::checks
