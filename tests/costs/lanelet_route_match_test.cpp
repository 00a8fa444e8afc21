// TR1's route matcher on small hand-built networks: overlapping lanelets at the start, successors
// and a lane change, and a fork decided by alignment.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/costs/lanelet_route_match.hpp>
#include <frenetix/costs/tr1_cost.hpp>

namespace frenetix::costs {
namespace {

constexpr double kRadius = 1.674 / 2.5;  // vehicle 1

/// A lanelet 3.5 m wide around a straight centre line from a to b (1 m vertex spacing).
scenario::Lanelet straight(int id, Vec2 a, Vec2 b) {
    scenario::Lanelet l;
    l.id = id;
    const double len = distance(a, b);
    const Vec2 u = (1.0 / len) * (b - a);
    const Vec2 n{-u.y, u.x};
    const int k = static_cast<int>(std::ceil(len));
    for (int i = 0; i <= k; ++i) {
        const Vec2 c = a + (len * i / k) * u;
        l.left.points.push_back(c + 1.75 * n);
        l.right.points.push_back(c - 1.75 * n);
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

scenario::Scenario network(std::vector<scenario::Lanelet> lanes) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_MatchTest-1_1_T-1";
    d.lanelets = std::move(lanes);
    scenario::PlanningProblem p;  // a scenario needs one; the matcher does not look at it
    p.id = 100;
    p.initial_state.position = {0.0, 0.0};
    p.initial_state.orientation = scenario::RealRange::of(0.0);
    p.initial_state.velocity = scenario::RealRange::of(10.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 50);
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

/// States at 10 m/s along the given points (heading from point to point).
std::vector<scenario::SolutionState> drive(const std::vector<Vec2>& points) {
    std::vector<scenario::SolutionState> out;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 d =
            i + 1 < points.size() ? points[i + 1] - points[i] : points[i] - points[i - 1];
        scenario::SolutionState s;
        s.time = static_cast<int>(i);
        s.x = points[i].x;
        s.y = points[i].y;
        s.orientation = std::atan2(d.y, d.x);
        s.velocity = 10.0;
        out.push_back(s);
    }
    return out;
}

std::vector<Vec2> line(Vec2 a, Vec2 b, int n) {
    std::vector<Vec2> p;
    for (int i = 0; i <= n; ++i)
        p.push_back(a + (static_cast<double>(i) / n) * (b - a));
    return p;
}

TEST(LaneletRouteMatch, StartOnOverlappingLaneletsKeepsTheOneDrivenAlong) {
    // Lanelet 3 crosses lanelet 5 at x = 30; the ego starts on both and drives along 5. Taking
    // the first touching lanelet (3) would measure the lane-centre offset to the crossing lane.
    const auto s =
        network({straight(3, {30.0, -30.0}, {30.0, 30.0}), straight(5, {0.0, 0.0}, {100.0, 0.0})});
    const auto states = drive(line({29.0, 0.0}, {60.0, 0.0}, 31));
    EXPECT_EQ(match_lanelet_route(s, states, kRadius, 0.1), (std::vector<int>{5}));
    const auto c = compute_tr1(s, states, 1.674, Tr1Weights{});
    ASSERT_TRUE(c.computed) << c.reason;
    EXPECT_NEAR(c.lane_center, 0.0, 1e-9);
}

TEST(LaneletRouteMatch, FollowsSuccessorsAndALaneChange) {
    // 1 -> 2 along y = 0, 4 left of 2 (same direction); the ego changes into 4 after x = 70.
    auto l1 = straight(1, {0.0, 0.0}, {50.0, 0.0});
    auto l2 = straight(2, {50.0, 0.0}, {100.0, 0.0});
    auto l4 = straight(4, {50.0, 3.5}, {100.0, 3.5});
    l1.successors = {2};
    l2.predecessors = {1};
    l2.adjacent_left = scenario::Adjacent{4, scenario::DrivingDirection::same};
    l4.adjacent_right = scenario::Adjacent{2, scenario::DrivingDirection::same};
    const auto s = network({l1, l2, l4});
    std::vector<Vec2> path = line({5.0, 0.0}, {70.0, 0.0}, 65);
    for (const Vec2 p : line({71.0, 0.175}, {90.0, 3.5}, 19))
        path.push_back(p);
    for (const Vec2 p : line({91.0, 3.5}, {98.0, 3.5}, 7))
        path.push_back(p);
    EXPECT_EQ(match_lanelet_route(s, drive(path), kRadius, 0.1), (std::vector<int>{1, 2, 4}));
}

TEST(LaneletRouteMatch, AForkStillOpenAtTheEndGoesToTheBetterAlignedBranch) {
    // 1 forks into 3 (30 degrees to the left, listed first) and 2 (straight on); the trajectory
    // ends at x = 53, still touching both: the straight branch follows its heading.
    auto l1 = straight(1, {0.0, 0.0}, {50.0, 0.0});
    auto l2 = straight(2, {50.0, 0.0}, {100.0, 0.0});
    const double a = 30.0 * std::acos(-1.0) / 180.0;
    auto l3 = straight(3, {50.0, 0.0}, {50.0 + 50.0 * std::cos(a), 50.0 * std::sin(a)});
    l1.successors = {3, 2};
    const auto s = network({l1, l3, l2});
    const auto states = drive(line({40.0, 0.0}, {53.0, 0.0}, 13));
    EXPECT_EQ(match_lanelet_route(s, states, kRadius, 0.1), (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace frenetix::costs
