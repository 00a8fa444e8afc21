#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/checks/goal.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

using scenario::Circle;
using scenario::GoalRegion;
using scenario::GoalState;
using scenario::Polygon;
using scenario::RealRange;
using scenario::Rectangle;
using scenario::StepRange;

const scenario::Scenario& fixture() {
    static const auto s = scenario::read_scenario_from_string(test::small_scenario_xml());
    return s;
}

GoalState at_time(int a, int b) {
    GoalState g;
    g.time = StepRange::between(a, b);
    return g;
}

TEST(Goal, TimeIntervalIsClosed) {
    const GoalState g = at_time(20, 30);
    EXPECT_FALSE(is_goal_reached({{}, 0, 0, 19}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{}, 0, 0, 20}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{}, 0, 0, 30}, g, fixture()));
    EXPECT_FALSE(is_goal_reached({{}, 0, 0, 31}, g, fixture()));
}

TEST(Goal, VelocityInterval) {
    GoalState g = at_time(0, 10);
    g.velocity = RealRange::between(5.0, 10.0);
    EXPECT_TRUE(is_goal_reached({{}, 0, 5.0, 1}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{}, 0, 10.0, 1}, g, fixture()));
    EXPECT_FALSE(is_goal_reached({{}, 0, 10.01, 1}, g, fixture()));
    EXPECT_FALSE(is_goal_reached({{}, 0, 4.99, 1}, g, fixture()));
}

TEST(Goal, RotatedRectangleBoundaryCounts) {
    GoalState g = at_time(0, 10);
    // 10 x 4 rectangle at (100, 50) turned by 90 degrees: x in [98, 102], y in [45, 55].
    g.position = GoalRegion{{}, {Rectangle{10.0, 4.0, {100.0, 50.0}, kPi / 2}}, {}};
    EXPECT_TRUE(is_goal_reached({{100.0, 50.0}, 0, 0, 5}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{101.9, 54.9}, 0, 0, 5}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{102.0, 55.0}, 0, 0, 5}, g, fixture()));   // corner
    EXPECT_FALSE(is_goal_reached({{104.0, 50.0}, 0, 0, 5}, g, fixture()));  // inside unrotated
    EXPECT_FALSE(is_goal_reached({{100.0, 55.1}, 0, 0, 5}, g, fixture()));
}

TEST(Goal, CircleAndPolygonAndSeveralShapes) {
    GoalState g = at_time(0, 10);
    g.position = GoalRegion{
        {}, {Circle{2.0, {0.0, 0.0}}, Polygon{{{10.0, 0.0}, {14.0, 0.0}, {12.0, 3.0}}}}, {}};
    EXPECT_TRUE(is_goal_reached({{2.0, 0.0}, 0, 0, 1}, g, fixture()));   // circle boundary
    EXPECT_FALSE(is_goal_reached({{1.5, 1.5}, 0, 0, 1}, g, fixture()));  // 2.12 from the centre
    EXPECT_TRUE(is_goal_reached({{12.0, 1.0}, 0, 0, 1}, g, fixture()));  // in the triangle
    EXPECT_TRUE(is_goal_reached({{11.0, 1.5}, 0, 0, 1}, g, fixture()));  // on its left edge
    EXPECT_FALSE(is_goal_reached({{10.5, 2.0}, 0, 0, 1}, g, fixture()));
}

TEST(Goal, LaneletsAndPoints) {
    GoalState g = at_time(0, 10);
    g.position = GoalRegion{{{500.0, 500.0}}, {}, {2}};  // lanelet 2: x in [50, 100], |y| <= 1.75
    EXPECT_TRUE(is_goal_reached({{75.0, 0.0}, 0, 0, 1}, g, fixture()));
    EXPECT_TRUE(is_goal_reached({{75.0, 1.75}, 0, 0, 1}, g, fixture()));  // on the bound
    EXPECT_FALSE(is_goal_reached({{25.0, 0.0}, 0, 0, 1}, g, fixture()));  // lanelet 1
    EXPECT_TRUE(is_goal_reached({{500.0, 500.0}, 0, 0, 1}, g, fixture()));
}

TEST(Goal, OrientationWrapsAtPlusMinusPi) {
    // [3.0, 3.3] straddles +pi: -3.1 (= 3.18 after wrapping) is inside, 0 is not.
    EXPECT_TRUE(angle_in_interval(-3.1, 3.0, 3.3));
    EXPECT_TRUE(angle_in_interval(3.1, 3.0, 3.3));
    EXPECT_FALSE(angle_in_interval(-2.9, 3.0, 3.3));
    EXPECT_FALSE(angle_in_interval(0.0, 3.0, 3.3));
    // [-3.3, -3.0] likewise from below.
    EXPECT_TRUE(angle_in_interval(3.1, -3.3, -3.0));
    EXPECT_TRUE(angle_in_interval(-3.1, -3.3, -3.0));
    EXPECT_FALSE(angle_in_interval(2.9, -3.3, -3.0));
    // Angles given with extra turns.
    EXPECT_TRUE(angle_in_interval(0.1 + 4 * kPi, -0.2, 0.2));
    EXPECT_TRUE(angle_in_interval(-0.1 - 6 * kPi, -0.2, 0.2));
    // Boundaries count.
    EXPECT_TRUE(angle_in_interval(0.2, -0.2, 0.2));
    EXPECT_TRUE(angle_in_interval(-0.2, -0.2, 0.2));
    EXPECT_TRUE(angle_in_interval(1.0, 0.0, 2 * kPi));
    GoalState g = at_time(0, 10);
    g.orientation = RealRange::between(3.0, 3.3);
    EXPECT_TRUE(is_goal_reached({{}, -3.1, 0, 1}, g, fixture()));
    EXPECT_FALSE(is_goal_reached({{}, 1.0, 0, 1}, g, fixture()));
}

TEST(Goal, AnyGoalStateOfTheProblemSuffices) {
    const auto& p = *fixture().find_planning_problem(40);
    // The fixture's third goal: time 70..80 only.
    EXPECT_TRUE(is_goal_reached({{-1000.0, -1000.0}, 2.0, 99.0, 75}, p, fixture()));
    // The first: lanelet 2, time 20..50, velocity 0..15.
    EXPECT_TRUE(is_goal_reached({{60.0, 0.0}, 0.0, 10.0, 30}, p, fixture()));
    EXPECT_FALSE(is_goal_reached({{60.0, 0.0}, 0.0, 20.0, 65}, p, fixture()));
    scenario::PlanningProblem none;
    EXPECT_FALSE(is_goal_reached({{}, 0, 0, 0}, none, fixture()));
}

}  // namespace
}  // namespace frenetix::checks
