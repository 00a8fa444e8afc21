#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/costs/obstacles_ahead.hpp>

namespace frenetix::costs {
namespace {

TEST(ObstaclesAhead, NearestAheadInTheBandByHand) {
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
    EXPECT_NEAR(obstacles_ahead_cost(table, s, d, gap_offset, 0.1), want, 1e-15);
}

TEST(ObstaclesAhead, CloserCostsMoreAndStepsBeyondTheTableCountNothing) {
    ObstaclesAlongPlan table;
    const std::vector<FrenetObstacle> one{{50.0, 0.5}};
    table.add_step(one);
    table.add_step(one);
    const std::vector<double> d{0.0, 0.0, 0.0};
    const double far =
        obstacles_ahead_cost(table, std::vector<double>{10.0, 10.0, 10.0}, d, 0.0, 0.1);
    const double near =
        obstacles_ahead_cost(table, std::vector<double>{40.0, 40.0, 40.0}, d, 0.0, 0.1);
    EXPECT_NEAR(far, 0.1 * 2 * std::exp(-0.2 * 40.0), 1e-15);  // two table steps, not three
    EXPECT_NEAR(near, 0.1 * 2 * std::exp(-0.2 * 10.0), 1e-15);
    EXPECT_GT(near, far);
    table.clear();
    EXPECT_EQ(table.steps(), 0U);
    EXPECT_EQ(obstacles_ahead_cost(table, std::vector<double>{40.0}, d, 0.0, 0.1), 0.0);
}

}  // namespace
}  // namespace frenetix::costs
