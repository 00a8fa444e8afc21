// reach_by_arcs: the arc formula by hand, its round trip, a constructed corner that the box can
// and one it cannot take, a goal behind, and CHN_Sha-12's corner (lanelet 15), which no forward
// path of vehicle 1 takes.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/checks/box_reach.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

constexpr double kPi = std::numbers::pi;

VehicleParameters vehicle1() {
    return load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
}

Vec2 centre_of(const VehicleParameters& p, const ReachPose& q) {
    return q.rear + p.b_r * Vec2{std::cos(q.heading), std::sin(q.heading)};
}

bool in_polygon(Vec2 c, const std::vector<Vec2>& poly) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2 a = poly[i], b = poly[j];
        if ((a.y > c.y) != (b.y > c.y) && c.x < a.x + (c.y - a.y) * (b.x - a.x) / (b.y - a.y))
            in = !in;
    }
    return in;
}

std::vector<Vec2> outline(const scenario::Lanelet& l) {
    std::vector<Vec2> poly(l.left.points.begin(), l.left.points.end());
    poly.insert(poly.end(), l.right.points.rbegin(), l.right.points.rend());
    return poly;
}

TEST(BoxReach, ArcsByHand) {
    // A quarter circle of radius 2 to the left: (0, 0) heading east to (2, 2) heading north.
    const ReachPose q = arc_pose({{0.0, 0.0}, 0.0}, 0.5, 0.5 * kPi * 2.0);
    EXPECT_NEAR(q.rear.x, 2.0, 1e-12);
    EXPECT_NEAR(q.rear.y, 2.0, 1e-12);
    EXPECT_NEAR(q.heading, 0.5 * kPi, 1e-12);
    // The same curvature backwards: the rear swings back and left, the heading turns right.
    const ReachPose b = arc_pose({{0.0, 0.0}, 0.0}, 0.5, -0.5 * kPi * 2.0);
    EXPECT_NEAR(b.rear.x, -2.0, 1e-12);
    EXPECT_NEAR(b.rear.y, 2.0, 1e-12);
    EXPECT_NEAR(b.heading, -0.5 * kPi, 1e-12);
    // Straight.
    const ReachPose s = arc_pose({{1.0, 1.0}, 0.5 * kPi}, 0.0, 3.0);
    EXPECT_NEAR(s.rear.x, 1.0, 1e-12);
    EXPECT_NEAR(s.rear.y, 4.0, 1e-12);
}

TEST(BoxReach, AnArcBackUndoesTheArc) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        const ReachPose q{{50.0 * u(rng), 50.0 * u(rng)}, 4.0 * u(rng)};
        const double kappa = 0.6 * u(rng), length = 2.0 * u(rng);
        const ReachPose back = arc_pose(arc_pose(q, kappa, length), kappa, -length);
        EXPECT_NEAR(back.rear.x, q.rear.x, 1e-9);
        EXPECT_NEAR(back.rear.y, q.rear.y, 1e-9);
        EXPECT_NEAR(back.heading, q.heading, 1e-12);
    }
}

/// A lane of half width `half` along a left quarter circle of centre-line radius `radius`
/// between two 12 m straights (lanelets 1 -> 2 -> 3, east then north).
scenario::Scenario corner(double radius, double half) {
    auto lane = [&](int id, int from, int to, auto at) {
        scenario::Lanelet l;
        l.id = id;
        for (int i = from; i <= to; ++i) {
            double h = 0.0;
            const Vec2 c = at(i, h);
            const Vec2 n{-std::sin(h), std::cos(h)};
            l.left.points.push_back(c + half * n);
            l.right.points.push_back(c - half * n);
        }
        l.types = {scenario::LaneletType::urban};
        return l;
    };
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_ReachCorner-1_1_T-1";
    d.lanelets = {lane(1, 0, 12,
                       [](int i, double& h) {
                           h = 0.0;
                           return Vec2{i - 12.0, 0.0};
                       }),
                  lane(2, 0, 30,
                       [&](int i, double& h) {
                           h = 0.5 * kPi * i / 30.0;
                           return Vec2{radius * std::sin(h), radius * (1.0 - std::cos(h))};
                       }),
                  lane(3, 0, 12, [&](int i, double& h) {
                      h = 0.5 * kPi;
                      return Vec2{radius, radius + i};
                  })};
    d.lanelets[0].successors = {2};
    d.lanelets[1].predecessors = {1};
    d.lanelets[1].successors = {3};
    d.lanelets[2].predecessors = {2};
    scenario::PlanningProblem problem = test::planning_problem(1, {-9.0, 0.0}, 0.0, 5.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 100);
    problem.goal_states.push_back(g);
    d.planning_problems.push_back(problem);
    return scenario::Scenario::create(std::move(d));
}

ReachResult through_corner(double radius, double half, bool reverse) {
    const scenario::Scenario s = corner(radius, half);
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    const VehicleParameters p = vehicle1();
    const std::vector<ReachPose> starts = {{{-9.0 - p.b_r, 0.0}, 0.0}};
    ReachSearch search;
    search.reverse = reverse;
    return reach_by_arcs(
        road, p, starts, [&](Vec2 c, double) { return c.y > radius + 6.0; },
        [](const ReachPose&) { return true; }, search);
}

TEST(BoxReach, AWideCornerIsTakenForwardAndEveryStepOfThePathIsOnTheRoad) {
    const double radius = 7.0, half = 1.75;
    const ReachResult r = through_corner(radius, half, false);
    ASSERT_FALSE(r.path.empty());
    const VehicleParameters p = vehicle1();
    const DrivableArea road = DrivableArea::build(corner(radius, half), RoadConfig{});
    for (std::size_t i = 0; i < r.path.size(); ++i) {
        const ReachPose& q = r.path[i];
        EXPECT_TRUE(road.contains(OrientedBox(centre_of(p, q), q.heading, p.length, p.width)));
        if (i > 0) {  // one forward arc apart: the chord is at most the arc, never backwards
            const Vec2 d = q.rear - r.path[i - 1].rear;
            EXPECT_LE(std::hypot(d.x, d.y), 0.1 + 1e-9);
            EXPECT_GT(d.x * std::cos(r.path[i - 1].heading) + d.y * std::sin(r.path[i - 1].heading),
                      0.0);
        }
    }
    EXPECT_GT(centre_of(p, r.path.back()).y, radius + 6.0);
}

TEST(BoxReach, BestFirstFindsTheCornerExitWithFewerPoses) {
    const double radius = 7.0, half = 1.75;
    const scenario::Scenario s = corner(radius, half);
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    const VehicleParameters p = vehicle1();
    const std::vector<ReachPose> starts = {{{-9.0 - p.b_r, 0.0}, 0.0}};
    auto exit = [&](Vec2 c, double) { return c.y > radius + 6.0; };
    auto anywhere = [](const ReachPose&) { return true; };
    const ReachResult bfs = reach_by_arcs(road, p, starts, exit, anywhere, ReachSearch{});
    const ReachResult best = reach_by_arcs(
        road, p, starts, exit, anywhere, ReachSearch{},
        [&](Vec2 c) { return std::hypot(radius - c.x, std::max(0.0, radius + 6.0 - c.y)); });
    ASSERT_FALSE(bfs.path.empty());
    ASSERT_FALSE(best.path.empty());
    EXPECT_LT(best.poses, bfs.poses / 4);
    EXPECT_GT(centre_of(p, best.path.back()).y, radius + 6.0);
    for (const ReachPose& q : best.path)
        EXPECT_TRUE(road.contains(OrientedBox(centre_of(p, q), q.heading, p.length, p.width)));
}

TEST(BoxReach, ANarrowTightCornerIsNotTakenEvenWithReversing) {
    // 2.3 m wide on a 3 m centre-line radius: the 4.30 m box sweeps more than the lane, and the
    // lane leaves no room to turn in several moves.
    for (const bool reverse : {false, true}) {
        const ReachResult r = through_corner(3.0, 1.15, reverse);
        EXPECT_TRUE(r.path.empty()) << reverse;
        EXPECT_TRUE(r.complete) << reverse;
        EXPECT_GT(r.poses, 1000U) << reverse;
    }
}

TEST(BoxReach, AGoalBehindIsReachedOnlyBackwards) {
    const scenario::Scenario s = corner(7.0, 1.75);
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    const VehicleParameters p = vehicle1();
    const std::vector<ReachPose> starts = {{{-4.0 - p.b_r, 0.0}, 0.0}};
    auto behind = [](Vec2 c, double) { return c.x < -7.0; };
    auto anywhere = [](const ReachPose&) { return true; };
    ReachSearch search;
    EXPECT_TRUE(reach_by_arcs(road, p, starts, behind, anywhere, search).path.empty());
    search.reverse = true;
    const ReachResult r = reach_by_arcs(road, p, starts, behind, anywhere, search);
    ASSERT_FALSE(r.path.empty());
    EXPECT_LT(centre_of(p, r.path.back()).x, -7.0);
    EXPECT_GT(std::cos(r.path.back().heading), 0.9);  // still facing east: it backed up
}

TEST(BoxReach, RefusesAResolutionThatCannotSearch) {
    const scenario::Scenario s = corner(7.0, 1.75);
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    ReachSearch bad;
    bad.arc_m = 0.0;
    EXPECT_THROW((void)reach_by_arcs(
                     road, vehicle1(), {}, [](Vec2, double) { return true; },
                     [](const ReachPose&) { return true; }, bad),
                 std::invalid_argument);
}

/// CHN_Sha-12's corner: start poses across lanelets 11 and 12, 8.3 m before their end, heading
/// along them (+-0.1 rad); the goal is lanelet 10 (the planning problem's), the region within
/// 25 m of lanelet 15's start.
ReachResult sha12_corner(const scenario::Scenario& s, const VehicleParameters& p, bool reverse) {
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    const scenario::Lanelet& l11 = *s.find_lanelet(11);
    const Vec2 end = l11.center.back(), before = l11.center[l11.center.size() - 2];
    const double h = std::atan2(end.y - before.y, end.x - before.x);
    const Vec2 dir{std::cos(h), std::sin(h)}, normal{-dir.y, dir.x};
    std::vector<ReachPose> starts;
    for (int i = -25; i <= 25; ++i) {
        for (int j = -4; j <= 4; ++j) {
            const double heading = h + 0.025 * j;
            const Vec2 c = end - 8.3 * dir + 0.1 * i * normal;
            starts.push_back({c - p.b_r * Vec2{std::cos(heading), std::sin(heading)}, heading});
        }
    }
    const std::vector<Vec2> goal = outline(*s.find_lanelet(10));
    const Vec2 corner = s.find_lanelet(15)->center.front();
    ReachSearch search;
    search.reverse = reverse;
    return reach_by_arcs(
        road, p, starts, [&](Vec2 c, double) { return in_polygon(c, goal); },
        [&](const ReachPose& q) {
            const Vec2 d = centre_of(p, q) - corner;
            return std::hypot(d.x, d.y) <= 25.0;
        },
        search);
}

TEST(BoxReach, ChnSha12sCornerHasNoForwardPathForVehicle1) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const auto s = scenario::read_scenario(*dir / "noninteractive" / "CHN_Sha-12_2_T-1.xml");
    const VehicleParameters p = vehicle1();
    // Forward: every pose of the region the box reaches searched, none in lanelet 10.
    const ReachResult fw = sha12_corner(s, p, false);
    EXPECT_TRUE(fw.path.empty());
    EXPECT_TRUE(fw.complete);
    // A box 0.15 m smaller a side (4.00 x 1.37 m) gets through (0.12 m does not).
    VehicleParameters smaller = p;
    smaller.length -= 0.3;
    smaller.width -= 0.3;
    EXPECT_FALSE(sha12_corner(s, smaller, false).path.empty());
    // With reversing the box gets there: a turn onto lanelet 16 to the end of lanelet 13, then
    // backwards down lanelet 14 into lanelet 10 (the last pose heads against lanelet 10).
    const ReachResult rev = sha12_corner(s, p, true);
    ASSERT_FALSE(rev.path.empty());
    const scenario::Lanelet& l10 = *s.find_lanelet(10);
    const Vec2 a = l10.center.front(), b = l10.center[1];
    const double lane = std::atan2(b.y - a.y, b.x - a.x);
    EXPECT_LT(std::cos(rev.path.back().heading - lane), 0.0);
    auto visits = [&](int lanelet) {
        const std::vector<Vec2> poly = outline(*s.find_lanelet(lanelet));
        return std::any_of(rev.path.begin(), rev.path.end(),
                           [&](const ReachPose& q) { return in_polygon(centre_of(p, q), poly); });
    };
    EXPECT_TRUE(visits(16));
    EXPECT_TRUE(visits(14));
}

}  // namespace
}  // namespace frenetix::checks
