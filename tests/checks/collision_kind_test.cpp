// A collision classified by the other vehicle's state at the hit: a follower driving into the
// ego from behind, or something else (ahead, crossing, slower).
#include <numbers>

#include <gtest/gtest.h>

#include <frenetix/checks/collision_kind.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

/// The straight road with one car (ID 50) at step 10 at `at`, heading `heading`, at `speed`.
scenario::Scenario with_car(Vec2 at, double heading, double speed) {
    scenario::ScenarioData d = test::straight_road_scenario(false).data();
    d.obstacles.push_back(scenario::rectangle_obstacle(
        50, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car, 4.5, 1.8,
        {scenario::exact_state(at - Vec2{speed, 0.0}, heading, speed, 9),
         scenario::exact_state(at, heading, speed, 10)}));
    return scenario::Scenario::create(std::move(d));
}

scenario::SolutionState ego_at(double x, double heading, double speed) {
    scenario::SolutionState e;
    e.time = 10;
    e.x = x;
    e.orientation = heading;
    e.velocity = speed;
    return e;
}

TEST(CollisionKind, AFasterCarBehindInTheSameDirectionDroveIntoTheEgo) {
    const auto s = with_car({46.0, 0.0}, 0.1, 15.0);
    const auto k = classify_collision(s, CollisionHit{10, 50}, ego_at(50.0, 0.0, 5.0));
    ASSERT_TRUE(k.has_value());
    EXPECT_TRUE(k->from_behind);
    EXPECT_NEAR(k->closing_speed_mps, 15.0 * std::cos(0.1) - 5.0, 1e-12);
}

TEST(CollisionKind, ACarAheadCrossingOrSlowerIsNotFromBehind) {
    const CollisionHit hit{10, 50};
    // Ahead of the ego (the ego drove into it).
    EXPECT_FALSE(classify_collision(with_car({54.0, 0.0}, 0.0, 3.0), hit, ego_at(50.0, 0.0, 10.0))
                     ->from_behind);
    // Behind but crossing at a right angle.
    EXPECT_FALSE(classify_collision(with_car({48.0, 0.0}, std::numbers::pi / 2, 10.0), hit,
                                    ego_at(50.0, 0.0, 2.0))
                     ->from_behind);
    // Behind, same direction, but slower than the ego (the ego reversed into it).
    const auto slow =
        classify_collision(with_car({46.0, 0.0}, 0.0, 2.0), hit, ego_at(50.0, 0.0, 5.0));
    EXPECT_FALSE(slow->from_behind);
    EXPECT_NEAR(slow->closing_speed_mps, -3.0, 1e-12);
}

TEST(CollisionKind, UnknownObstacleStepOrPoseGivesNoKind) {
    const auto s = with_car({46.0, 0.0}, 0.0, 15.0);
    EXPECT_FALSE(classify_collision(s, CollisionHit{10, 51}, ego_at(50.0, 0.0, 5.0)).has_value());
    EXPECT_FALSE(classify_collision(s, CollisionHit{30, 50}, ego_at(50.0, 0.0, 5.0)).has_value());
    EXPECT_FALSE(
        classify_collision(s, CollisionHit{10, -1, true}, ego_at(50.0, 0.0, 5.0)).has_value());
}

}  // namespace
}  // namespace frenetix::checks
