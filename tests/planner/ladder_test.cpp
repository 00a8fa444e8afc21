// Every rung of the fallback ladder, forced by a constructed situation: which rung decided, and
// that the executed steps stay KS-feasible and collision-free where a way out exists.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/settings.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

#include "../support/test_support.hpp"
#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

const std::string kConfigs = FRENETIX_TEST_CONFIG_DIR;

PlannerSetup setup() {
    PlannerSetup s = test::shipped_setup();
    s.planner.loop.cycle_budget_work = 0;  // the ladder climbs as far as the situation needs
    // The situations are built to force their rungs through what the horizon holds; the cost of
    // a deadline beyond it (the goal far down the blocked road) would change the approach.
    s.planner.costs.goal_miss_beyond_horizon = 0.0;
    return s;
}

scenario::Obstacle parked(int id, Vec2 at, double theta = 0.0) {
    return scenario::rectangle_obstacle(id, scenario::ObstacleRole::static_obstacle,
                                        scenario::ObstacleType::parked_vehicle, 4.5, 1.8,
                                        {scenario::exact_state(at, theta, 0.0, 0)});
}

struct Outcome {
    std::array<std::size_t, kRungCount> decided{};
    checks::SolutionVerdict verdict;
    std::string describe() const {
        std::string s;
        for (std::size_t k = 0; k < kRungCount; ++k)
            s += std::string(to_string(static_cast<Rung>(k))) + " " + std::to_string(decided[k]) +
                 ", ";
        for (const auto& r : verdict.reasons)
            s += "\n  " + r;
        return s;
    }
};

Outcome run(const scenario::Scenario& s, const PlannerSetup& cfg) {
    const ScenarioRun r = plan_scenario(s, cfg);
    Outcome o;
    o.decided = r.problems[0].decided;
    o.verdict = checks::check_solution(s, r.solution, kConfigs + "/vehicles", checks::RoadConfig{});
    return o;
}

scenario::Scenario road_with(std::vector<scenario::Obstacle> obstacles, double v0 = 10.0,
                             std::optional<double> steering = std::nullopt, double theta = 0.0) {
    auto d = frenetix::test::straight_road_scenario(false).data();
    for (auto& o : obstacles)
        d.obstacles.push_back(std::move(o));
    auto& init = d.planning_problems[0].initial_state;
    init.velocity = scenario::RealRange::of(v0);
    init.orientation = scenario::RealRange::of(theta);
    if (steering)
        init.steering_angle = scenario::RealRange::of(*steering);
    return scenario::Scenario::create(std::move(d));
}

std::size_t count(const Outcome& o, Rung r) {
    return o.decided[static_cast<std::size_t>(r)];
}

std::size_t total(const Outcome& o) {
    std::size_t n = 0;
    for (const std::size_t k : o.decided)
        n += k;
    return n;
}

// The open road: the first sampling level decides every cycle, and the solution is valid.
TEST(Ladder, OpenRoadIsDecidedByTheFirstLevel) {
    const Outcome o = run(road_with({}), setup());
    EXPECT_EQ(count(o, Rung::sampling), total(o)) << o.describe();
    EXPECT_TRUE(o.verdict.valid()) << o.describe();
}

// Both lanes blocked 40 m ahead: once the safety margin leaves nothing, the smaller margins and
// then the stopping profiles decide; the ego stops short of the cars.
TEST(Ladder, BlockedLanesAheadAreDecidedBySmallerMarginsAndEmergencyStops) {
    const Outcome o = run(road_with({parked(61, {40.0, 0.0}), parked(62, {40.0, 3.5})}), setup());
    EXPECT_GT(count(o, Rung::reduced_margin), 0u) << o.describe();
    EXPECT_GT(count(o, Rung::emergency), 0u) << o.describe();
    EXPECT_TRUE(o.verdict.collision_free) << o.describe();
    EXPECT_TRUE(o.verdict.feasible) << o.describe();
    EXPECT_TRUE(o.verdict.on_road) << o.describe();
}

// Blocked 25 m ahead at 10 m/s: the stopping profiles, then the previous plan and braking while
// at rest (no candidate leaves the standstill), still without contact.
TEST(Ladder, ABlockedStandstillKeepsThePreviousPlanThenBrakes) {
    const Outcome o = run(road_with({parked(61, {25.0, 0.0}), parked(62, {25.0, 3.5})}), setup());
    EXPECT_GT(count(o, Rung::emergency), 0u) << o.describe();
    EXPECT_GT(count(o, Rung::previous_plan), 0u) << o.describe();
    EXPECT_GT(count(o, Rung::brake), 0u) << o.describe();
    EXPECT_TRUE(o.verdict.collision_free) << o.describe();
    EXPECT_TRUE(o.verdict.feasible) << o.describe();
}

// Cars staggered just ahead in both lanes: a denser level and the KS manoeuvres are needed.
TEST(Ladder, StaggeredCarsCloseAheadNeedADenserLevelAndTheManoeuvres) {
    const Outcome o = run(road_with({parked(61, {21.5, 0.0}), parked(62, {24.0, 3.5})}), setup());
    EXPECT_GT(count(o, Rung::densified), 0u) << o.describe();
    EXPECT_GT(count(o, Rung::manoeuvre), 0u) << o.describe();
    EXPECT_TRUE(o.verdict.collision_free) << o.describe();
    EXPECT_TRUE(o.verdict.feasible) << o.describe();
}

// Starting steered hard (0.5 rad at 6 m/s): the Frenet bundle cannot leave that curvature, the
// open-loop manoeuvres straighten the car, and the run ends valid.
TEST(Ladder, AHardSteeredStartIsStraightenedByTheManoeuvres) {
    const Outcome o = run(road_with({}, 6.0, 0.5), setup());
    EXPECT_GT(count(o, Rung::manoeuvre), 0u) << o.describe();
    EXPECT_TRUE(o.verdict.valid()) << o.describe();
}

// With the levels checked against a tenth of the real steering-rate bounds, a start steered at
// 0.12 rad cannot be straightened by any level: the relaxed rung decides, and execution (clamped
// to the real bounds) stays KS-feasible.
TEST(Ladder, TightSteeringRateBoundsAreRelaxedByTheRelaxedRung) {
    PlannerSetup tight = setup();
    tight.planner.loop.steering_rate_factor = 0.1;
    const Outcome o = run(road_with({}, 9.0, 0.12), tight);
    EXPECT_GT(count(o, Rung::relaxed), 0u) << o.describe();
    EXPECT_TRUE(o.verdict.valid()) << o.describe();
}

// Turned 1.2 rad across the road at the start: no rung finds a plan, so every cycle brakes.
TEST(Ladder, NoPlanAtAllBrakesEveryCycle) {
    const Outcome o = run(road_with({}, 3.0, std::nullopt, 1.2), setup());
    EXPECT_EQ(count(o, Rung::brake), total(o)) << o.describe();
    EXPECT_GT(total(o), 0u);
    EXPECT_TRUE(o.verdict.feasible) << o.describe();
    EXPECT_TRUE(o.verdict.collision_free) << o.describe();
}

}  // namespace
}  // namespace frenetix::planner
