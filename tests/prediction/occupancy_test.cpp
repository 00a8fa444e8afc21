#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/common/polygon.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::prediction {
namespace {

const scenario::Scenario& fixture() {
    static const auto s = scenario::read_scenario_from_string(test::small_scenario_xml());
    return s;
}

TEST(Occupancy, GroundTruthExistsOnlyBetweenFirstAndLastState) {
    // Fixture: static obstacle 30 (box + circle) and car 31 with states at steps 0, 1, 2.
    const Occupancy w = Occupancy::build(fixture(), 0, 5, PredictionConfig{});
    EXPECT_EQ(w.obstacle_count(), 2u);
    auto count = [&](int step, int id) {
        int n = 0;
        for (const auto& s : w.at(step))
            n += s.obstacle_id == id;
        return n;
    };
    for (int k = 0; k < 5; ++k)
        EXPECT_EQ(count(k, 30), 2) << k;  // static: every step, 2 parts
    EXPECT_EQ(count(0, 31), 1);
    EXPECT_EQ(count(2, 31), 1);
    EXPECT_EQ(count(3, 31), 0);  // after its last state the car no longer exists
    EXPECT_TRUE(w.at(5).empty());
    EXPECT_TRUE(w.at(-1).empty());
    // Car 31 at step 2: centre (12, 0), heading 0, 4 x 1.8.
    for (const auto& s : w.at(2)) {
        if (s.obstacle_id != 31)
            continue;
        EXPECT_EQ(s.kind, OccupancyShape::Kind::box);
        EXPECT_NEAR(s.box.center().x, 12.0, 1e-12);
        EXPECT_NEAR(s.aabb.max_x, 14.0, 1e-12);
        EXPECT_NEAR(s.aabb.max_y, 0.9, 1e-12);
    }
    // Static 30: rectangle centre (1, 0.5) relative to the state at (80, 0), rotated 0.1 rad on
    // its own; the circle sits at the state position.
    for (const auto& s : w.at(0)) {
        if (s.obstacle_id != 30)
            continue;
        if (s.kind == OccupancyShape::Kind::box) {
            EXPECT_NEAR(s.box.center().x, 81.0, 1e-12);
            EXPECT_NEAR(s.box.center().y, 0.5, 1e-12);
        } else {
            EXPECT_EQ(s.kind, OccupancyShape::Kind::circle);
            EXPECT_NEAR(s.center.x, 80.0, 1e-12);
        }
    }
}

TEST(Occupancy, TrajectoryStatesFollowTheInitialStateStepByStepAsInThePublicChecker) {
    // The public checker's collision object holds the initial state, then one trajectory state
    // per step, whatever time the states carry. A trajectory that repeats the initial step 0
    // (as ZAM_Zip-2_1_T-1's does) is therefore one step late and one step longer.
    scenario::Obstacle o;
    o.role = scenario::ObstacleRole::dynamic_obstacle;
    scenario::State init;
    init.time = {0, 0};
    init.position = {0.0, 0.0};
    o.initial_state = init;
    for (int k = 0; k < 3; ++k) {
        scenario::State st;
        st.time = {k, k};
        st.position = {10.0 * k + 1.0, 0.0};
        o.trajectory.push_back(st);
    }
    EXPECT_EQ(state_at(o, -1), nullptr);
    ASSERT_NE(state_at(o, 0), nullptr);
    EXPECT_EQ(state_at(o, 0)->position.x, 0.0);   // the initial state
    EXPECT_EQ(state_at(o, 1)->position.x, 1.0);   // the state stamped 0
    EXPECT_EQ(state_at(o, 3)->position.x, 21.0);  // the state stamped 2, at step 3
    EXPECT_EQ(state_at(o, 4), nullptr);
    // A regular trajectory (times 1, 2, 3): the state stamped k at step k.
    for (int k = 0; k < 3; ++k)
        o.trajectory[static_cast<std::size_t>(k)].time = {k + 1, k + 1};
    for (int k = 1; k <= 3; ++k)
        EXPECT_EQ(state_at(o, k)->time.start, k);
}

TEST(Occupancy, ConstantVelocityAndTurnRateWithInflation) {
    std::string xml = test::small_scenario_xml();
    const auto begin = xml.find("    <trajectory>");
    const auto end = xml.find("</signalSeries>") + std::string("</signalSeries>").size();
    xml.erase(begin, end - begin);  // car 31 now has its initial state only (interactive form)
    const auto s = scenario::read_scenario_from_string(xml);
    PredictionConfig cfg;
    cfg.inflation_per_s = 1.0;
    const Occupancy w = Occupancy::build(s, 0, 31, cfg);
    // 10 m/s along x from (10, 0): at step 30 (3 s) the centre is at (40, 0), the box grown by 3 m.
    for (const auto& sh : w.at(30)) {
        if (sh.obstacle_id != 31)
            continue;
        EXPECT_NEAR(sh.box.center().x, 40.0, 1e-9);
        EXPECT_NEAR(sh.box.half_length(), 0.5 * (4.0 + 3.0), 1e-12);
        EXPECT_NEAR(sh.box.half_width(), 0.5 * (1.8 + 3.0), 1e-12);
    }
    // Turning at 0.1 rad/s: after 3 s the heading is 0.3 and the centre on the circle of radius
    // v / w = 100 m.
    xml = test::replace_once(xml, "<acceleration><exact>0.5</exact></acceleration>",
                             "<acceleration><exact>0.5</exact></acceleration>\n      "
                             "<yawRate><exact>0.1</exact></yawRate>");
    const auto turning = scenario::read_scenario_from_string(xml);
    const Occupancy wt = Occupancy::build(turning, 0, 31, PredictionConfig{});
    for (const auto& sh : wt.at(30)) {
        if (sh.obstacle_id != 31)
            continue;
        EXPECT_NEAR(sh.box.center().x, 10.0 + 100.0 * std::sin(0.3), 1e-9);
        EXPECT_NEAR(sh.box.center().y, 100.0 * (1.0 - std::cos(0.3)), 1e-9);
        EXPECT_NEAR(std::atan2(sh.box.axis_u().y, sh.box.axis_u().x), 0.3, 1e-12);
    }
}

// The lateral margin widens a vehicle known by its state from the first step (length as
// before); a vehicle with a trajectory is placed exactly, not widened.
TEST(Occupancy, LateralMarginWidensOnlyStatePredictedVehicles) {
    std::string xml = test::small_scenario_xml();
    const auto with_trajectory = scenario::read_scenario_from_string(xml);
    const auto begin = xml.find("    <trajectory>");
    const auto end = xml.find("</signalSeries>") + std::string("</signalSeries>").size();
    xml.erase(begin, end - begin);
    const auto state_only = scenario::read_scenario_from_string(xml);
    PredictionConfig cfg;
    cfg.inflation_per_s = 1.0;
    cfg.lateral_margin = 0.6;
    const Occupancy w = Occupancy::build(state_only, 0, 31, cfg);
    int seen = 0;
    for (const int step : {0, 30}) {
        const double t = step * 0.1;
        for (const auto& sh : w.at(step)) {
            if (sh.obstacle_id != 31)
                continue;
            ++seen;
            EXPECT_NEAR(sh.box.half_length(), 0.5 * (4.0 + t), 1e-12) << step;
            EXPECT_NEAR(sh.box.half_width(), 0.5 * (1.8 + t + 0.6), 1e-12) << step;
        }
    }
    EXPECT_EQ(seen, 2);
    PredictionConfig no_margin = cfg;
    no_margin.lateral_margin = 0.0;
    const Occupancy exact = Occupancy::build(with_trajectory, 0, 31, cfg);
    const Occupancy plain = Occupancy::build(with_trajectory, 0, 31, no_margin);
    seen = 0;
    for (int step = 0; step < 31; ++step) {
        ASSERT_EQ(exact.at(step).size(), plain.at(step).size());
        for (std::size_t i = 0; i < exact.at(step).size(); ++i) {
            if (exact.at(step)[i].obstacle_id != 31)
                continue;
            ++seen;
            EXPECT_EQ(exact.at(step)[i].box.half_width(), plain.at(step)[i].box.half_width());
        }
    }
    EXPECT_GT(seen, 0);
}

TEST(Occupancy, ReachFilterDropsOnlyUnreachableObstacles) {
    const auto s = scenario::make_default_scenario();
    const Occupancy all = Occupancy::build(s, 0, 31, PredictionConfig{});
    EXPECT_EQ(all.obstacle_count(), 4u);
    // From the ego start (10 m along the road), 60 m of reach: the parked car at 185 m and the
    // truck starting at 90 m (123 m after 3 s) are out of reach; the two cars are not.
    const Vec2 ego = s.planning_problems()[0].initial_state.position;
    const Occupancy near = Occupancy::build(s, 0, 31, PredictionConfig{}, ReachFilter{ego, 60.0});
    EXPECT_EQ(near.obstacle_count(), 2u);
    EXPECT_EQ(near.filtered_out(), 2u);
}

TEST(Occupancy, UncertainOrientationIsTheEnclosingRectangleOfCommonroadIo) {
    // Car 31 (4 x 1.8) at step 1 has orientation [-0.1, 0.1]: one box at the middle orientation,
    // 4 + |(1 - cos 0.1) 4 - sin 0.1 * 1.8| long and 1.8 + |(1 - cos 0.1) 1.8 - sin 0.1 * 4| wide
    // (Althoff & Dolan 2014, as commonroad-io's occupancy_shape_from_state).
    const Occupancy w = Occupancy::build(fixture(), 0, 3, PredictionConfig{});
    const OccupancyShape* car = nullptr;
    for (const auto& s : w.at(1))
        car = s.obstacle_id == 31 ? &s : car;
    ASSERT_NE(car, nullptr);
    ASSERT_EQ(car->kind, OccupancyShape::Kind::box);
    const double l = 4.0 + std::abs((1.0 - std::cos(0.1)) * 4.0 - std::sin(0.1) * 1.8);
    const double wd = 1.8 + std::abs((1.0 - std::cos(0.1)) * 1.8 - std::sin(0.1) * 4.0);
    EXPECT_NEAR(2.0 * car->box.half_length(), l, 1e-12);
    EXPECT_NEAR(2.0 * car->box.half_width(), wd, 1e-12);
    EXPECT_NEAR(car->box.center().x, 11.0, 1e-12);
    // The box covers the car turned anywhere in the interval.
    for (double a : {-0.1, -0.05, 0.05, 0.1}) {
        for (const Vec2 c : rectangle_corners({11.0, 0.0}, 4.0, 1.8, a))
            EXPECT_TRUE(car->box.contains(c)) << a;
    }
}

TEST(Occupancy, RegionPositionCoversEveryPlaceTheRegionAllows) {
    // Car 31 at step 1 somewhere in a triangle (centroid (11.33, 0.67), bounds centre (11, 1)),
    // orientation [-0.1, 0.1]: the box covers the car at every vertex of the region at every
    // orientation of the interval, and commonroad-io's box (centred on the centroid).
    const auto s = scenario::read_scenario_from_string(test::replace_once(
        test::small_scenario_xml(), "<position><point><x>11.0</x><y>0.0</y></point></position>",
        "<position><polygon><point><x>10</x><y>0</y></point><point><x>12</x><y>0</y></point>"
        "<point><x>12</x><y>2</y></point></polygon></position>"));
    const Occupancy w = Occupancy::build(s, 0, 3, PredictionConfig{});
    const OccupancyShape* car = nullptr;
    for (const auto& sh : w.at(1))
        car = sh.obstacle_id == 31 ? &sh : car;
    ASSERT_NE(car, nullptr);
    for (const Vec2 p : {Vec2{10, 0}, Vec2{12, 0}, Vec2{12, 2}, Vec2{11.5, 1.0}}) {
        for (double a : {-0.1, 0.0, 0.1}) {
            for (const Vec2 c : rectangle_corners(p, 4.0, 1.8, a))
                EXPECT_TRUE(car->box.contains(c)) << p.x << "," << p.y << " " << a;
        }
    }
    const double l_v = 4.0 + std::abs((1.0 - std::cos(0.1)) * 4.0 - std::sin(0.1) * 1.8);
    const double w_v = 1.8 + std::abs((1.0 - std::cos(0.1)) * 1.8 - std::sin(0.1) * 4.0);
    for (const Vec2 c :
         rectangle_corners({34.0 / 3.0, 2.0 / 3.0}, 2.0 + l_v - 1e-9, 2.0 + w_v - 1e-9, 0.0))
        EXPECT_TRUE(car->box.contains(c)) << "commonroad-io's box corner " << c.x << "," << c.y;
}

}  // namespace
}  // namespace frenetix::prediction
