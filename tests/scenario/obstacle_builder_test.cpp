// The one obstacle builder: states split into initial state and trajectory, the rectangle
// centred on them. (Scenarios built from such obstacles, the default scenario and the tests'
// straight road, are validated wherever they are created.)
#include <gtest/gtest.h>

#include <frenetix/scenario/obstacle_builder.hpp>

namespace frenetix::scenario {
namespace {

TEST(ObstacleBuilder, FirstStateIsTheInitialOneTheRestTheTrajectory) {
    const State a = exact_state({1.0, 2.0}, 0.5, 3.0, 4);
    EXPECT_EQ(a.position.x, 1.0);
    EXPECT_EQ(a.position.y, 2.0);
    EXPECT_EQ(a.orientation, RealRange::of(0.5));
    EXPECT_EQ(a.velocity, RealRange::of(3.0));
    EXPECT_EQ(a.time, StepRange::of(4));
    EXPECT_FALSE(a.acceleration.has_value());
    const Obstacle o = rectangle_obstacle(
        9, ObstacleRole::dynamic_obstacle, ObstacleType::bus, 12.0, 2.5,
        {a, exact_state({1.3, 2.0}, 0.5, 3.0, 5), exact_state({1.6, 2.0}, 0.5, 3.0, 6)});
    EXPECT_EQ(o.id, 9);
    EXPECT_EQ(o.type, ObstacleType::bus);
    ASSERT_TRUE(o.initial_state.has_value());
    EXPECT_EQ(*o.initial_state, a);
    ASSERT_EQ(o.trajectory.size(), 2u);
    EXPECT_EQ(o.trajectory[1].time, StepRange::of(6));
    ASSERT_EQ(o.shape.size(), 1u);
    const auto& r = std::get<Rectangle>(o.shape[0]);
    EXPECT_EQ(r.length, 12.0);
    EXPECT_EQ(r.width, 2.5);
    EXPECT_EQ(r.center.x, 0.0);  // centred on the states
    EXPECT_THROW((void)rectangle_obstacle(1, ObstacleRole::dynamic_obstacle, ObstacleType::car, 4.0,
                                          2.0, {}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace frenetix::scenario
