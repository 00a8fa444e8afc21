// Route search and reference path on hand-built lanelet networks.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>
#include <frenetix/curvilinear/reference_path.hpp>
#include <frenetix/curvilinear/route.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::curvilinear {
namespace {

using scenario::Lanelet;
using scenario::ScenarioData;

/// A straight lane segment from x0 to x1 centred at y.
Lanelet lane(int id, double x0, double x1, double y, double width = 3.5) {
    Lanelet l;
    l.id = id;
    const int n = std::max(2, static_cast<int>((x1 - x0) / 5.0) + 1);
    for (int i = 0; i < n; ++i) {
        const double x = x0 + (x1 - x0) * i / (n - 1);
        l.left.points.push_back({x, y + width / 2});
        l.right.points.push_back({x, y - width / 2});
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

/// Three sections of two parallel lanes: right lanes 1-2-3 (y = 0), left lanes 11-12-13 (y = 3.5).
ScenarioData two_lane_road() {
    ScenarioData d;
    d.meta.benchmark_id = "ZAM_RouteTest-1_1_T-1";
    for (int k = 0; k < 3; ++k) {
        Lanelet r = lane(1 + k, 100.0 * k, 100.0 * (k + 1), 0.0);
        Lanelet l = lane(11 + k, 100.0 * k, 100.0 * (k + 1), 3.5);
        r.adjacent_left = scenario::Adjacent{l.id, scenario::DrivingDirection::same};
        l.adjacent_right = scenario::Adjacent{r.id, scenario::DrivingDirection::same};
        if (k > 0) {
            r.predecessors = {r.id - 1};
            l.predecessors = {l.id - 1};
        }
        if (k < 2) {
            r.successors = {r.id + 1};
            l.successors = {l.id + 1};
        }
        d.lanelets.push_back(r);
        d.lanelets.push_back(l);
    }
    scenario::PlanningProblem p;
    p.id = 100;
    p.initial_state.position = {10.0, 0.0};
    p.initial_state.velocity = scenario::RealRange::of(10.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 100);
    g.position = scenario::GoalRegion{{}, {}, {13}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return d;
}

TEST(Route, OneLaneChangeToTheGoalLane) {
    const auto s = scenario::Scenario::create(two_lane_road());
    const Route r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_EQ(r.start_lanelets, std::vector<int>{1});
    EXPECT_EQ(r.goal_lanelets, std::vector<int>{13});
    EXPECT_EQ(r.lane_changes(), 1);
    ASSERT_EQ(r.lanelets.size(), 4u);  // 1, one change somewhere, then the left lane to 13
    EXPECT_EQ(r.lanelets.front(), 1);
    EXPECT_EQ(r.lanelets.back(), 13);
    EXPECT_EQ(r.steps[0], Step::start);
    // Deterministic: the same answer every time.
    EXPECT_EQ(plan_route(s, s.planning_problems()[0], RouteConfig{}).lanelets, r.lanelets);
}

TEST(Route, ExcludedTypesAreAvoidedAndReasonsGiven) {
    ScenarioData d = two_lane_road();
    d.lanelets[3].types = {scenario::LaneletType::bicycle_lane};  // lanelet 12: the left middle
    d.lanelets[2].types = {scenario::LaneletType::sidewalk};      // lanelet 2: the right middle
    const auto s = scenario::Scenario::create(d);
    const Route blocked = plan_route(s, s.planning_problems()[0], RouteConfig{});
    EXPECT_FALSE(blocked.found);
    EXPECT_NE(blocked.reason.find("cannot be reached"), std::string::npos) << blocked.reason;

    RouteConfig allow_all;
    allow_all.excluded_types.clear();
    EXPECT_TRUE(plan_route(s, s.planning_problems()[0], allow_all).found);

    ScenarioData off = two_lane_road();
    off.planning_problems[0].initial_state.position = {10.0, 50.0};
    const auto s2 = scenario::Scenario::create(off);
    const Route none = plan_route(s2, s2.planning_problems()[0], RouteConfig{});
    EXPECT_FALSE(none.found);
    EXPECT_NE(none.reason.find("no drivable lanelet under the initial position"),
              std::string::npos);
}

TEST(Route, StartsOnlyOnLanesTheEgoFacesAlong) {
    // Lane 21 runs against lanes 1-2-3 over lane 1 (as a junction's turning lanes overlap), and
    // the goal region touches both: heading +x the route starts on 1, heading -x on 21.
    ScenarioData d = two_lane_road();
    Lanelet back = lane(21, 0.0, 100.0, 0.0);
    std::reverse(back.left.points.begin(), back.left.points.end());
    std::reverse(back.right.points.begin(), back.right.points.end());
    std::swap(back.left, back.right);
    d.lanelets.push_back(back);
    d.planning_problems[0].initial_state.orientation = scenario::RealRange::of(0.1);
    d.planning_problems[0].goal_states[0].position =
        scenario::GoalRegion{{}, {scenario::Circle{1.0, {50.0, 0.0}}}, {}};
    auto s = scenario::Scenario::create(d);
    Route r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_EQ(r.start_lanelets, (std::vector<int>{1}));
    EXPECT_EQ(r.lanelets.front(), 1);
    EXPECT_NEAR(lanelet_heading_at(*s.find_lanelet(21), {10.0, 0.0}), kPi, 1e-12);
    d.planning_problems[0].initial_state.orientation = scenario::RealRange::of(3.0);
    s = scenario::Scenario::create(d);
    r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_EQ(r.start_lanelets, (std::vector<int>{21}));
}

TEST(Route, ShapeGoalAndNoPositionGoal) {
    ScenarioData d = two_lane_road();
    d.planning_problems[0].goal_states[0].position =
        scenario::GoalRegion{{}, {scenario::Circle{1.0, {250.0, 0.0}}}, {}};
    auto s = scenario::Scenario::create(d);
    Route r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(r.lane_changes(), 0);

    d.planning_problems[0].goal_states[0].position.reset();
    s = scenario::Scenario::create(d);
    r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(r.goal_lanelets.empty());
    EXPECT_EQ(r.lanelets, (std::vector<int>{1, 2, 3}));  // the longest continuation ahead
}

TEST(Route, LanesOnASharedBoundAreNeighboursWithoutDeclaredAdjacency) {
    ScenarioData d = two_lane_road();
    for (auto& l : d.lanelets) {
        l.adjacent_left.reset();
        l.adjacent_right.reset();
    }
    // The left lanes carry other vertices than the right lanes (one in two dropped, one moved
    // along the line), so the shared marking is drawn twice with different points.
    for (auto& l : d.lanelets) {
        if (l.id < 11)
            continue;
        for (auto* b : {&l.left.points, &l.right.points}) {
            std::vector<Vec2> thinned;
            for (std::size_t i = 0; i < b->size(); i += 2)
                thinned.push_back((*b)[i]);
            if (thinned.back().x != b->back().x)
                thinned.push_back(b->back());
            thinned[1].x += 0.7;
            *b = thinned;
        }
    }
    auto s = scenario::Scenario::create(d);
    const Route r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_EQ(r.lane_changes(), 1);
    EXPECT_EQ(r.lanelets.back(), 13);

    // A bound that leaves the marking by 5 cm is not the same line: no neighbour, no route.
    d.lanelets[1].right.points[3].y += 0.05;  // lanelet 11
    d.lanelets[3].right.points[3].y += 0.05;  // lanelet 12
    d.lanelets[5].right.points[3].y += 0.05;  // lanelet 13
    s = scenario::Scenario::create(d);
    EXPECT_FALSE(plan_route(s, s.planning_problems()[0], RouteConfig{}).found);
}

TEST(Route, TimeOnlyGoalContinuationEndsWhereTheEgoCanReachByTheGoalTime) {
    ScenarioData d = two_lane_road();
    d.planning_problems[0].goal_states[0].position.reset();
    d.planning_problems[0].goal_states[0].time = scenario::StepRange::between(0, 50);  // 5 s
    auto s = scenario::Scenario::create(d);
    RouteConfig c;
    c.reach_accel_mps2 = 2.0;  // 10 m/s * 5 s + 2 * 25 / 2 = 75 m: lanelet 1 (0..100) suffices
    Route r = plan_route(s, s.planning_problems()[0], c);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1}));
    c.reach_accel_mps2 = 10.0;  // 175 m: from x = 0 that reaches into lanelet 2
    r = plan_route(s, s.planning_problems()[0], c);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1, 2}));
}

/// Lane 1 (x 0..100, y 0) forks into a straight lane 2 (x 100..200) and a U-turn 5 (a half
/// circle of radius 8 m around (100, -8)) into a long lane 6 back (x 100..-400 at y -16).
ScenarioData fork_with_u_turn() {
    ScenarioData d;
    d.meta.benchmark_id = "ZAM_RouteTest-2_1_T-1";
    Lanelet l1 = lane(1, 0.0, 100.0, 0.0);
    Lanelet l2 = lane(2, 100.0, 200.0, 0.0);
    Lanelet l5;
    l5.id = 5;
    l5.types = {scenario::LaneletType::urban};
    for (int i = 0; i <= 18; ++i) {
        const double a = kPi / 2 - kPi * i / 18.0;  // from the top of the circle round its right
        const Vec2 dir{std::cos(a), std::sin(a)};
        l5.left.points.push_back(Vec2{100.0, -8.0} + dir * (8.0 + 1.75));
        l5.right.points.push_back(Vec2{100.0, -8.0} + dir * (8.0 - 1.75));
    }
    Lanelet l6 = lane(6, 100.0, -400.0, -16.0);
    std::swap(l6.left.points, l6.right.points);  // driven towards -x: its left is at -y
    l1.successors = {2, 5};
    l2.predecessors = {1};
    l5.predecessors = {1};
    l5.successors = {6};
    l6.predecessors = {5};
    d.lanelets = {l1, l2, l5, l6};
    scenario::PlanningProblem p;
    p.id = 100;
    p.initial_state.position = {10.0, 0.0};
    p.initial_state.velocity = scenario::RealRange::of(10.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 50);  // 5 s
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return d;
}

TEST(Route, TimeOnlyGoalGoesStraightAtAForkNotIntoAUTurn) {
    ScenarioData d = fork_with_u_turn();
    auto s = scenario::Scenario::create(d);
    RouteConfig c;
    c.reach_accel_mps2 = 2.0;  // 75 m from the start: lanelet 1 and a little of the next
    c.max_continuation_m = 2000.0;
    // From x = 0: 75 m is inside lanelet 1; the chain stops there either way.
    Route r = plan_route(s, s.planning_problems()[0], c);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1}));
    // 175 m: into the next lanelet. The U-turn's side is 25 + 500 m longer, but the straight
    // lane (100 m) covers the 75 m left: straight on.
    c.reach_accel_mps2 = 10.0;
    r = plan_route(s, s.planning_problems()[0], c);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1, 2}));
    // 1,000 m: the straight lane cannot cover the 900 m left; only the U-turn's side goes on.
    c.reach_accel_mps2 = 76.0;  // 50 + 38 * 25 = 1000 m
    r = plan_route(s, s.planning_problems()[0], c);
    EXPECT_EQ(r.lanelets, (std::vector<int>{1, 5, 6}));
}

/// A quarter circle of radius 60 m from (100, 0), heading +x: clockwise (a right turn, centre
/// (100, -60)) or counter-clockwise (left, centre (100, 60)).
Lanelet quarter_turn(int id, bool right) {
    Lanelet l;
    l.id = id;
    l.types = {scenario::LaneletType::urban};
    const double side = right ? -1.0 : 1.0;
    const Vec2 centre{100.0, 60.0 * side};
    for (int i = 0; i <= 18; ++i) {
        const double a = -side * kPi / 2 + side * (kPi / 2) * i / 18.0;
        const Vec2 dir{std::cos(a), std::sin(a)};
        // The left bound is outside a right turn and inside a left one.
        l.left.points.push_back(centre + dir * (60.0 - side * 1.75));
        l.right.points.push_back(centre + dir * (60.0 + side * 1.75));
    }
    return l;
}

TEST(Route, TimeOnlyGoalTakesEachBranchOfAForkByContinuation) {
    ScenarioData d = fork_with_u_turn();
    d.lanelets.resize(2);  // lane 1 and the straight lane 2
    d.lanelets.push_back(quarter_turn(3, true));
    d.lanelets.push_back(quarter_turn(4, false));
    d.lanelets[0].successors = {2, 3, 4};
    d.lanelets[2].predecessors = {1};
    d.lanelets[3].predecessors = {1};
    auto s = scenario::Scenario::create(d);
    RouteConfig c;
    c.reach_accel_mps2 = 10.0;  // 175 m from x = 0: 75 m past the fork, each branch covers it
    const std::pair<Continuation, int> cases[] = {{Continuation::straightest, 2},
                                                  {Continuation::longest, 2},
                                                  {Continuation::rightmost, 3},
                                                  {Continuation::leftmost, 4}};
    for (const auto& [how, branch] : cases) {
        c.continuation = how;
        const Route r = plan_route(s, s.planning_problems()[0], c);
        ASSERT_TRUE(r.found) << to_string(how);
        EXPECT_EQ(r.lanelets, (std::vector<int>{1, branch})) << to_string(how);
    }
}

TEST(Route, ContinuationsLoadInOrderAndRefuseUnknownOrNone) {
    const std::string head =
        "lane_change_cost_m: 30.0\nexcluded_types: [sidewalk]\nmax_continuation_m: 2000.0\n"
        "reach_accel_mps2: 11.5\nlead_in_out_m: 60.0\n";
    const RouteConfig c = RouteConfig::from_config(
        ConfigNode::load_text(head + "continuations: [longest, straightest]\n", "route.yaml"));
    EXPECT_EQ(c.continuations,
              (std::vector<Continuation>{Continuation::longest, Continuation::straightest}));
    EXPECT_EQ(c.continuation, Continuation::longest);  // the first is the regular route
    EXPECT_EQ(to_string(Continuation::straightest), "straightest");
    EXPECT_EQ(to_string(Continuation::rightmost), "rightmost");
    EXPECT_EQ(to_string(Continuation::leftmost), "leftmost");
    const RouteConfig all = RouteConfig::from_config(ConfigNode::load_text(
        head + "continuations: [straightest, longest, rightmost, leftmost]\n", "route.yaml"));
    EXPECT_EQ(all.continuations.size(), 4U);
    for (const char* bad : {"continuations: [shortest]\n", "continuations: []\n", ""}) {
        try {
            (void)RouteConfig::from_config(ConfigNode::load_text(head + bad, "route.yaml"));
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find("continuations"), std::string::npos) << e.what();
        }
    }
}

TEST(ReferencePath, LaneChangeIsSmoothAndStaysBetweenTheLanes) {
    const auto s = scenario::Scenario::create(two_lane_road());
    const Route r = plan_route(s, s.planning_problems()[0], RouteConfig{});
    ReferencePathConfig cfg;
    const CurvilinearFrame f(build_reference_path(s, r, cfg));
    // Covers the route plus the straight extensions at both ends.
    // (The spline ends a control step inside its polygon, which is grown by two extra steps.)
    EXPECT_GE(f.length(), 300.0 + 2 * cfg.extension_m);
    EXPECT_LE(f.length(), 300.0 + 2 * cfg.extension_m + 4 * cfg.control_spacing_m);
    for (std::size_t i = 0; i < f.size(); ++i) {
        ASSERT_GE(f.y()[i], -1e-6);
        ASSERT_LE(f.y()[i], 3.5 + 1e-6);
    }
    // A 3.5 m change over 40 m with a quintic smooth step: |kappa| about 10 * 3.5 / 40^2 / ...
    // well below 0.05; and curvature continuous (no jump bigger than its rate allows).
    EXPECT_LT(f.max_abs_kappa(), 0.05);
    EXPECT_GT(f.max_abs_kappa(), 0.005);
    for (std::size_t i = 1; i < f.size(); ++i) {
        ASSERT_LT(std::abs(f.kappa()[i] - f.kappa()[i - 1]), 0.002) << i;
    }
    EXPECT_EQ(f.to_frenet(s.planning_problems()[0].initial_state.position).status, FrameStatus::ok);
}

TEST(ReferencePath, SmoothsAKinkIntoBoundedCurvature) {
    // A 30-degree kink between two straight 50 m pieces.
    std::vector<Vec2> kinked;
    for (int i = 0; i <= 50; ++i)
        kinked.push_back({static_cast<double>(i), 0.0});
    for (int i = 1; i <= 50; ++i) {
        kinked.push_back({50.0 + i * std::cos(0.5236), i * std::sin(0.5236)});
    }
    const ReferencePathConfig cfg;
    const CurvilinearFrame f(smooth_path(kinked, cfg));
    EXPECT_LT(f.max_abs_kappa(), 0.5);  // a raw 30-degree corner has unbounded curvature
    EXPECT_NEAR(f.theta().back() - f.theta().front(), 0.5236, 1e-3);
    // Vertices equally spaced.
    for (std::size_t i = 1; i < f.size(); ++i) {
        ASSERT_NEAR(f.s()[i] - f.s()[i - 1], cfg.spacing_m, 0.02 * cfg.spacing_m);
    }
    // The smoothed path follows the kinked one exactly away from the corner (farther than a
    // few control spacings, the spline's support).
    for (std::size_t i = 0; i < f.size(); ++i) {
        const Vec2 p{f.x()[i], f.y()[i]};
        if (p.x > 0.0 && p.x < 50.0 - 3.0 * cfg.control_spacing_m) {
            ASSERT_NEAR(p.y, 0.0, 1e-6);
        }
    }
}

TEST(ReferencePath, DefaultScenarioReport) {
    const auto s = scenario::make_default_scenario();
    const RouteReport r = analyze_route(s, s.planning_problems()[0], RouteConfig{},
                                        ReferencePathConfig{}, FrameConfig{});
    ASSERT_TRUE(r.frame.has_value()) << r.reason;
    EXPECT_TRUE(r.initial_in_domain);
    EXPECT_TRUE(r.goal_covered);
    EXPECT_TRUE(r.reason.empty());
    // The 150 m arc with the right lane 1.75 m outside it: kappa = 1 / 151.75.
    EXPECT_NEAR(r.max_curvature, 1.0 / 151.75, 2e-4);
    EXPECT_EQ(r.route.lanelets, (std::vector<int>{1, 2}));
    EXPECT_EQ(r.route.run_out, std::vector<int>{3});
}

}  // namespace
}  // namespace frenetix::curvilinear
