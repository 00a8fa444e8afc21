// The collision check against occupancy: hits with step and obstacle, touching, clearance.
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

using prediction::Occupancy;
using prediction::PredictionConfig;

const scenario::Scenario& fixture() {
    static const auto s = scenario::read_scenario_from_string(test::small_scenario_xml());
    return s;
}

TEST(Collision, HitsReportStepAndObstacleAndRespectTouching) {
    const Occupancy w = Occupancy::build(fixture(), 0, 5, PredictionConfig{});
    const EgoFootprint ego{4.0, 1.8};
    // Driving along y = 0 from x = 0 at 1 m per step: the car 31 occupies x in [8 + k, 12 + k].
    std::vector<double> x, y, th;
    for (int k = 0; k < 5; ++k) {
        x.push_back(3.0 + 1.5 * k);  // 3, 4.5, 6, 7.5, 9
        y.push_back(0.0);
        th.push_back(0.0);
    }
    // Ego front at 5 + 1.5k vs car rear at 8 + k: touching at k = 6 (beyond), but car 31 only
    // exists until step 2: no hit; then against a car that stays: move the ego up to it.
    EXPECT_FALSE(first_collision(w, 0, x, y, th, ego).has_value());
    x = {6.0, 6.5, 7.0, 7.5, 8.0};  // front 8, 8.5, 9 vs car rear 8, 9, 10: touching at step 0
    const auto hit = first_collision(w, 0, x, y, th, ego);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->step, 0);
    EXPECT_EQ(hit->obstacle_id, 31);
    x = {5.99, 6.5, 7.0, 20.0, 20.0};  // 1 cm gap at step 0, 0.5 m gap at steps 1 and 2
    EXPECT_FALSE(first_collision(w, 0, x, y, th, ego).has_value());
    // Static obstacle 30 (circle at (80, 0), box centred at (81, 0.5) reaching y ~ 1.7) from the
    // side, at a step inside the window but after the car has gone.
    x = {80.0};
    y = {1.4};
    th = {0.0};
    const auto side = first_collision(w, 3, x, y, th, ego);
    ASSERT_TRUE(side.has_value());
    EXPECT_EQ(side->obstacle_id, 30);
    EXPECT_EQ(side->step, 3);
}

TEST(Collision, ClearanceIsTheSmallestGapOverAllStepsAndZeroOnContact) {
    const Occupancy w = Occupancy::build(fixture(), 0, 5, PredictionConfig{});
    const EgoFootprint ego{4.0, 1.8};
    // Car 31 (4 x 1.8, centred on y = 0) at x = 10, 11, 12 for steps 0..2.
    std::vector<double> x{5.99, 6.5}, y{0.0, 0.0}, th{0.0, 0.0};
    // Ego fronts 7.99 and 8.5 against car rears 8 and 9: gaps 0.01 and 0.5.
    auto gap = checks::min_clearance(w, 0, x, y, th, ego);
    ASSERT_TRUE(gap.has_value());
    EXPECT_NEAR(*gap, 0.01, 1e-9);
    x = {6.0};  // touching
    EXPECT_EQ(*checks::min_clearance(w, 0, x, y, th, ego), 0.0);
    // Beside the car at step 0: ego box y in [2.1, 3.9], car up to 0.9: 1.2 m.
    x = {10.0};
    y = {3.0};
    th = {0.0};
    EXPECT_NEAR(*checks::min_clearance(w, 0, x, y, th, ego), 1.2, 1e-9);
    // Corner to corner: the ego's rear-right corner (13, 1.9) against the car's front-left
    // corner (12, 0.9): sqrt(2).
    x = {15.0};
    y = {2.8};
    EXPECT_NEAR(*checks::min_clearance(w, 0, x, y, th, ego), std::sqrt(2.0), 1e-9);
    // Outside the window no obstacle exists: nothing to measure.
    EXPECT_FALSE(checks::min_clearance(w, 40, x, y, th, ego).has_value());
}

}  // namespace
}  // namespace frenetix::checks
