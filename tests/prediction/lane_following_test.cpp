// Vehicles known by their state predicted along the lanelets (LaneGraph): on both successors of
// a fork, at their speed along the centre lines with their lateral offset kept, checked against
// positions worked out by hand; nothing for a vehicle on no lanelet in its direction.
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/prediction/lane_following.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

namespace frenetix::prediction {
namespace {

/// A lanelet of width 3.5 m whose centre is `centre`, its bounds `side(t)` to the left.
scenario::Lanelet lanelet(int id, const std::vector<Vec2>& centre,
                          const std::vector<Vec2>& left_of) {
    scenario::Lanelet l;
    l.id = id;
    for (std::size_t i = 0; i < centre.size(); ++i) {
        l.left.points.push_back(centre[i] + 1.75 * left_of[i]);
        l.right.points.push_back(centre[i] - 1.75 * left_of[i]);
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

/// Lanelet 1 east from (0, 0) to (50, 0); successors 2 on east to (100, 0) and 3 turning left on
/// a quarter circle of radius 20 m about (50, 20), in 1 degree chords.
scenario::Scenario fork() {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_LaneFollowing-1_1_T-1";
    auto straight = [](double x0, double x1) {
        std::vector<Vec2> c, n;
        for (int i = 0; i <= 10; ++i) {
            c.push_back({x0 + (x1 - x0) * i / 10.0, 0.0});
            n.push_back({0.0, 1.0});
        }
        return std::pair{c, n};
    };
    const auto [c1, n1] = straight(0, 50);
    const auto [c2, n2] = straight(50, 100);
    std::vector<Vec2> c3, n3;
    for (int i = 0; i <= 90; ++i) {
        const double phi = i * kPi / 180.0;
        c3.push_back({50.0 + 20.0 * std::sin(phi), 20.0 - 20.0 * std::cos(phi)});
        n3.push_back({-std::sin(phi), std::cos(phi)});
    }
    d.lanelets = {lanelet(1, c1, n1), lanelet(2, c2, n2), lanelet(3, c3, n3)};
    d.lanelets[0].successors = {2, 3};
    d.lanelets[1].predecessors = {1};
    d.lanelets[2].predecessors = {1};
    scenario::PlanningProblem p;
    p.id = 9;
    p.initial_state = scenario::exact_state({5, 0}, 0.0, 5.0, 0);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d), "fork");
}

scenario::Obstacle car(Vec2 at, double heading, double v) {
    return scenario::rectangle_obstacle(7, scenario::ObstacleRole::dynamic_obstacle,
                                        scenario::ObstacleType::car, 4.5, 1.8,
                                        {scenario::exact_state(at, heading, v, 0)});
}

const scenario::Rectangle& rect(const scenario::Shape& s) {
    return std::get<scenario::Rectangle>(s);
}

TEST(LaneFollowing, AVehicleBeforeAForkIsPredictedOnBothBranchesAtItsSpeedAndOffset) {
    const LaneGraph g(fork());
    PredictionConfig c;  // inflation 0.3 m/s, no margin
    const auto occ = g.predict(car({40, 0.5}, 0.0, 10.0), 0.1, 0, 31, c);
    ASSERT_EQ(occ.size(), 31U);
    // Step 5 (0.5 s): straight on along its heading, and both paths, still on lanelet 1.
    ASSERT_EQ(occ[5].shape.size(), 3U);
    for (const auto& s : occ[5].shape) {
        EXPECT_NEAR(rect(s).center.x, 45.0, 1e-9);
        EXPECT_NEAR(rect(s).center.y, 0.5, 1e-9);
        EXPECT_NEAR(rect(s).length, 4.5 + 0.15, 1e-9);
        EXPECT_NEAR(rect(s).width, 1.8 + 0.15, 1e-9);
    }
    // Step 20 (2 s, 20 m): 10 m into each successor, 0.5 m left of its centre line.
    ASSERT_EQ(occ[20].shape.size(), 2U);
    const auto& on = rect(occ[20].shape[0]);
    EXPECT_NEAR(on.center.x, 60.0, 1e-9);
    EXPECT_NEAR(on.center.y, 0.5, 1e-9);
    EXPECT_NEAR(on.orientation, 0.0, 1e-12);
    const auto& turn = rect(occ[20].shape[1]);
    const double phi = 10.0 / 20.0;  // the arc's angle after 10 m (chords: within 1 mm)
    EXPECT_NEAR(turn.center.x, 50.0 + 20.0 * std::sin(phi) - 0.5 * std::sin(phi), 2e-3);
    EXPECT_NEAR(turn.center.y, 20.0 - 20.0 * std::cos(phi) + 0.5 * std::cos(phi), 2e-3);
    EXPECT_NEAR(turn.orientation, phi, 1e-2);
    EXPECT_NEAR(turn.length, 4.5 + 0.6, 1e-9);
}

// At 20 m/s 5 m before the fork the 20 m turn (3 m/s^2 at 7.7 m/s) would need 42 m of braking
// at 4 m/s^2: it goes straight on. At 10 m/s 10 m before it, it can take either.
TEST(LaneFollowing, ABranchTooSharpToBrakeForIsNotTaken) {
    const LaneGraph g(fork());
    const auto fast = g.predict(car({45, 0}, 0.0, 20.0), 0.1, 0, 21, PredictionConfig{});
    ASSERT_EQ(fast.size(), 21U);
    ASSERT_EQ(fast[20].shape.size(), 1U);
    EXPECT_NEAR(rect(fast[20].shape[0]).center.x, 85.0, 1e-9);
    EXPECT_NEAR(rect(fast[20].shape[0]).center.y, 0.0, 1e-9);
    EXPECT_EQ(g.predict(car({40, 0}, 0.0, 10.0), 0.1, 0, 21, PredictionConfig{})[20].shape.size(),
              2U);
}

TEST(LaneFollowing, AStandingVehicleStaysAndOneAgainstTheLaneOrOffItIsNotPredicted) {
    const LaneGraph g(fork());
    const auto standing = g.predict(car({20, -0.3}, 0.0, 0.0), 0.1, 0, 11, PredictionConfig{});
    ASSERT_EQ(standing.size(), 11U);
    for (const auto& o : standing) {
        for (const auto& s : o.shape) {
            EXPECT_NEAR(rect(s).center.x, 20.0, 1e-9);
            EXPECT_NEAR(rect(s).center.y, -0.3, 1e-9);
        }
    }
    EXPECT_TRUE(g.predict(car({20, 0}, kPi, 8.0), 0.1, 0, 11, PredictionConfig{}).empty());
    EXPECT_TRUE(g.predict(car({20, 9}, 0.0, 8.0), 0.1, 0, 11, PredictionConfig{}).empty());
    // A window starting later: steps 5.. only, at their times.
    const auto later = g.predict(car({40, 0}, 0.0, 10.0), 0.1, 5, 3, PredictionConfig{});
    ASSERT_EQ(later.size(), 3U);
    EXPECT_EQ(later[0].time.start, 5);
    EXPECT_NEAR(rect(later[2].shape.back()).center.x, 47.0, 1e-9);
}

}  // namespace
}  // namespace frenetix::prediction
