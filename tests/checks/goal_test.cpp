#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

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

TEST(PreparedGoal, AnswersAsIsGoalReachedAndItsBoundNeverMissesAGoalState) {
    // The fixture's problem 40 (lanelet, shape and time-only goals) and a sample of the corpus:
    // random queries around every goal state's region, times and speeds.
    std::vector<scenario::Scenario> scenarios{fixture()};
    const auto dir = test::corpus_dir();
    if (dir) {
        std::size_t k = 0;
        std::vector<std::filesystem::path> files;
        for (const auto& f : std::filesystem::directory_iterator(*dir / "noninteractive"))
            files.push_back(f.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            if (k++ % 6 == 0)
                scenarios.push_back(scenario::read_scenario(f));
        }
    }
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::size_t queries = 0, reached = 0, goal_states = 0, fixture_reached = 0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const scenario::Scenario& s = scenarios[i];
        if (i == 1)
            fixture_reached = reached;
        for (const auto& p : s.planning_problems()) {
            goal_states += p.goal_states.size();
            const PreparedGoal prepared(p, s);
            for (const auto& g : p.goal_states) {
                // Points near the region: its lanelets' vertices, its shapes' centres.
                std::vector<Vec2> near{p.initial_state.position};
                if (g.position) {
                    for (int id : g.position->lanelets) {
                        if (const auto* l = s.find_lanelet(id)) {
                            near.insert(near.end(), l->left.points.begin(), l->left.points.end());
                            near.insert(near.end(), l->right.points.begin(), l->right.points.end());
                        }
                    }
                    for (const auto& shape : g.position->shapes)
                        near.push_back(scenario::region_center({shape}));
                }
                for (int n = 0; n < 300; ++n) {
                    const Vec2 c = near[rng() % near.size()];
                    GoalQuery q{{c.x + 4.0 * u(rng), c.y + 4.0 * u(rng)},
                                kPi * u(rng),
                                20.0 * (1.0 + u(rng)),
                                g.time.start +
                                    static_cast<int>((g.time.end - g.time.start + 4) * 0.5 *
                                                     (1.0 + u(rng))) -
                                    2};
                    const bool expected = is_goal_reached(q, p, s);
                    ASSERT_EQ(prepared.reached(q), expected) << s.meta().benchmark_id;
                    ++queries;
                    if (!expected)
                        continue;
                    ++reached;
                    // Any centre within the radius of a reaching state, any window holding it.
                    const double r = 30.0 * 0.5 * (1.0 + u(rng));
                    const double a = kPi * u(rng);
                    const Vec2 from{q.position.x + r * std::cos(a), q.position.y + r * std::sin(a)};
                    ASSERT_TRUE(prepared.may_reach(q.time_step, q.time_step, q.position, 0.0));
                    ASSERT_TRUE(prepared.may_reach(q.time_step - 3, q.time_step + 5, from, r));
                }
            }
        }
    }
    if (scenarios.size() == 1)
        fixture_reached = reached;
    EXPECT_EQ(queries, 300u * goal_states);
    // The fixture alone (its three goal states): 900 queries, of which the seeded draw puts this
    // many in a goal.
    EXPECT_GE(fixture_reached, 30u);
    if (!dir) {
        std::cout << "[ SKIPPED  ] the corpus part: scenario corpus not found (set "
                     "FRENETIX_SCENARIOS or provide ../shared/scenarios)\n";
        return;
    }
    EXPECT_GT(scenarios.size(), 20u);
    EXPECT_GT(reached, 50u + fixture_reached);
}

TEST(PreparedGoal, BoundRulesOutFarPlacesAndOtherTimes) {
    const auto& p = *fixture().find_planning_problem(40);
    const PreparedGoal g(p, fixture());
    // The time-only goal (steps 70..80) is anywhere: only the time window rules it out.
    EXPECT_TRUE(g.may_reach(75, 75, {1e5, 1e5}, 1.0));
    EXPECT_FALSE(g.may_reach(60, 69, {1e5, 1e5}, 1.0));
    // The lanelet goal (steps 20..50) holds (60, 0): near it, yes; 1 km away, no.
    EXPECT_TRUE(g.may_reach(30, 30, {60.0, 0.0}, 0.0));
    EXPECT_FALSE(g.may_reach(30, 30, {60.0, 1000.0}, 10.0));
    EXPECT_TRUE(g.may_reach(30, 30, {60.0, 1000.0}, 1000.0));
    scenario::PlanningProblem none;
    EXPECT_FALSE(PreparedGoal(none, fixture()).may_reach(0, 100, {}, 1e9));
}

}  // namespace
}  // namespace frenetix::checks
