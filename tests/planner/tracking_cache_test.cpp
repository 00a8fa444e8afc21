// TrackingCache: what the ladder's searches keep of a candidate's tracked path (its first goal
// state, the states known collision-free and on the road) must hold at every later, smaller
// margin, and a cached search must choose as a fresh one does.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/planner/selection.hpp>
#include <frenetix/planner/tracking.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario.hpp>

#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

using test::arc;

TEST(TrackingCache, WhatASearchKeepsHoldsAtEverySmallerMargin) {
    // Passing the car means leaving a road this narrow.
    const auto s = test::parked_car_on_arc(2.6);
    const auto world = prediction::Occupancy::build(s, 0, 31, prediction::PredictionConfig{});
    const auto road = checks::DrivableArea::build(s, checks::RoadConfig{});
    const VehicleParameters veh = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2);
    auto e = test::evaluator(2);
    e->evaluate(test::request(8, 10, 10));
    const std::size_t n = e->steps();

    // The goal: the rear axle within 3 m of (s = 45, d = -2) from step 15 on.
    Vec2 goal{};
    ASSERT_EQ(arc().to_cartesian(45.0, -2.0, goal), curvilinear::FrameStatus::ok);
    SelectionChecks checks;
    checks.road = &road;
    checks.road_box = {veh.length, veh.width, veh.b_r};
    checks.batch = 16;
    checks.reaches_goal = [&](int step, double x, double y, double, double) {
        return step >= 15 && std::hypot(x - goal.x, y - goal.y) < 3.0;
    };
    checks.goal_near = [&](int, int, Vec2 from, double reach) {
        return std::hypot(from.x - goal.x, from.y - goal.y) < 3.0 + reach;
    };
    checks.tracking = &veh;
    const std::size_t c0 = e->result().ranking[0];
    checks.start = {e->x(c0)[0], e->y(c0)[0], std::atan(veh.wheelbase() * e->kappa(c0)[0]),
                    e->v(c0)[0], e->theta(c0)[0]};
    std::vector<CandidateFate> fates, fresh_fates;

    // Each candidate's tracked path and its first goal state, simulated in full.
    std::vector<std::vector<double>> px, py, pt;
    std::vector<std::int32_t> first_goal;
    std::size_t reaching = 0;
    for (std::size_t c = 0; c < e->candidate_count(); ++c) {
        std::vector<double> x(n), y(n), t(n), v(n);
        simulate_tracking(veh, checks.start, e->v(c), e->kappa(c), checks.dt, x, y, t, v);
        std::int32_t g = TrackingCache::kNoGoal;
        for (std::size_t i = 0; i < n && g < 0; ++i) {
            if (checks.reaches_goal(static_cast<int>(i), x[i], y[i], t[i], v[i]))
                g = static_cast<std::int32_t>(i);
        }
        reaching += g >= 0 ? 1 : 0;
        first_goal.push_back(g);
        px.push_back(std::move(x));
        py.push_back(std::move(y));
        pt.push_back(std::move(t));
    }
    ASSERT_GT(reaching, 0u);
    auto collides_at = [&](std::size_t c, std::size_t i) {
        return checks::first_collision(world, static_cast<int>(i), {&px[c][i], 1}, {&py[c][i], 1},
                                       {&pt[c][i], 1}, checks.ego)
            .has_value();
    };
    auto on_road_at = [&](std::size_t c, std::size_t i) {
        return stays_on_road(road, {&px[c][i], 1}, {&py[c][i], 1}, {&pt[c][i], 1}, checks.road_box);
    };

    TrackingCache cache;
    cache.reset(e->candidate_count(), n);
    std::size_t kept_clear = 0, kept_goal = 0, off_road = 0, colliding = 0;
    for (const double margin : {1.5, 0.8, 0.3, 0.0}) {
        checks.ego = {veh.length + margin, veh.width + margin, veh.b_r};
        for (const bool goal_only : {true, false}) {
            checks.goal_only = goal_only;
            checks.cache = nullptr;
            checks.fates = &fresh_fates;
            const Selection fresh = select_collision_free(*e, world, 0, checks);
            checks.cache = &cache;
            checks.fates = &fates;
            const Selection cached = select_collision_free(*e, world, 0, checks);
            EXPECT_EQ(cached.candidate, fresh.candidate) << margin;
            EXPECT_EQ(cached.checked, fresh.checked) << margin;
            EXPECT_EQ(cached.colliding, fresh.colliding) << margin;
            EXPECT_EQ(cached.off_road, fresh.off_road) << margin;
            EXPECT_EQ(fates, fresh_fates) << margin;
            colliding += cached.colliding;
            off_road += cached.off_road;
        }
        // What the cache says of each candidate against the full simulation at this margin.
        for (std::size_t c = 0; c < e->candidate_count(); ++c) {
            const std::int32_t g = cache.goal(c);
            if (g != TrackingCache::kGoalUnknown) {
                ASSERT_EQ(g, first_goal[c]) << c;
                ++kept_goal;
            }
            const std::uint32_t clear = cache.clear(c);
            for (std::size_t i = 0; i < clear; ++i)
                ASSERT_FALSE(collides_at(c, i)) << margin << " candidate " << c << " state " << i;
            if (fates[c] == CandidateFate::colliding) {
                ASSERT_LT(clear, n) << c;
                ASSERT_TRUE(collides_at(c, clear)) << margin << " candidate " << c;
            }
            kept_clear += clear > 0 ? 1 : 0;
            // The fate is the first state that fails (up to the goal state, where the solution
            // would end), a collision before leaving the road at the same state.
            if (fates[c] == CandidateFate::colliding || fates[c] == CandidateFate::off_road) {
                const std::size_t len =
                    first_goal[c] >= 0 ? static_cast<std::size_t>(first_goal[c]) + 1 : n;
                std::size_t i = 0;
                while (i < len && !collides_at(c, i) && on_road_at(c, i))
                    ++i;
                ASSERT_LT(i, len) << c;
                EXPECT_EQ(fates[c],
                          collides_at(c, i) ? CandidateFate::colliding : CandidateFate::off_road)
                    << margin << " candidate " << c << " state " << i;
            }
            for (std::size_t i = 0; i < cache.road_ok(c); ++i)
                ASSERT_TRUE(on_road_at(c, i)) << c << " state " << i;
            if (const std::int32_t off = cache.road_off(c); off >= 0) {
                ASSERT_FALSE(on_road_at(c, static_cast<std::size_t>(off))) << c;
                for (std::int32_t i = 0; i < off; ++i)
                    ASSERT_TRUE(on_road_at(c, static_cast<std::size_t>(i))) << c << " state " << i;
            }
        }
    }
    // Not vacuous: the searches met collisions and the road's edge, and kept what they found.
    EXPECT_GT(colliding, 0u);
    EXPECT_GT(off_road, 0u);
    EXPECT_GT(kept_clear, 0u);
    EXPECT_GT(kept_goal, 0u);
}

// A larger box after a smaller one (not the ladder's order) forgets what was known clear.
TEST(TrackingCache, ALargerBoxForgetsTheStatesKnownClear) {
    TrackingCache cache;
    cache.reset(3, 31);
    cache.use_box({4.0, 1.6, 1.0});
    cache.clear(1) = 12;
    cache.use_box({3.9, 1.6, 1.0});  // inside: kept
    EXPECT_EQ(cache.clear(1), 12u);
    cache.use_box({3.9, 1.7, 1.0});  // wider: forgotten
    EXPECT_EQ(cache.clear(1), 0u);
    cache.clear(2) = 5;
    cache.use_box({3.9, 1.7, 0.0});  // moved: forgotten
    EXPECT_EQ(cache.clear(2), 0u);
    cache.goal(0) = 7;
    cache.reset(3, 31);  // another evaluation: nothing known
    EXPECT_EQ(cache.goal(0), TrackingCache::kGoalUnknown);
    EXPECT_EQ(cache.road_off(0), -1);
}

}  // namespace
}  // namespace frenetix::planner
