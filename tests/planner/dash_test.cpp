// Goal dashes (planner/dash): the hold phase's pure pursuit, a constructed overtaking with a goal
// that asks for a heading across the lane just past a parked car, and the corpus scenario that
// needs one (DEU_B471-1).
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/planner/dash.hpp>
#include <frenetix/planner/plan_config.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::planner {
namespace {

const std::filesystem::path kVehicles =
    std::filesystem::path(FRENETIX_TEST_CONFIG_DIR) / "vehicles";

VehicleParameters ford() {
    return load_vehicle(kVehicles, 1);
}

PlanConfig shipped() {
    return load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
}

scenario::Lanelet lane(int id, double y_right, double y_left) {
    scenario::Lanelet l;
    l.id = id;
    for (int i = 0; i <= 40; ++i) {
        l.left.points.push_back({-50.0 + 5.0 * i, y_left});
        l.right.points.push_back({-50.0 + 5.0 * i, y_right});
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

/// Two lanes east (right y in [-1.75, 1.75], left [1.75, 5.25]) over x in [-50, 150]; the ego at
/// the origin with 15 m/s; a parked car (4.5 x 1.8 m) at x = 60 in the right lane; the goal the
/// right lane's middle 2 m over x in [65, 95] heading `heading_lo`..`heading_hi` (a cut back in
/// from the left lane), by step `deadline`.
scenario::Scenario overtaking(double heading_lo, double heading_hi, int deadline) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_CutIn-1_1_T-1";
    d.lanelets = {lane(1, -1.75, 1.75), lane(2, 1.75, 5.25)};
    d.lanelets[0].adjacent_left = scenario::Adjacent{2, scenario::DrivingDirection::same};
    d.lanelets[1].adjacent_right = scenario::Adjacent{1, scenario::DrivingDirection::same};
    d.obstacles.push_back(scenario::rectangle_obstacle(
        50, scenario::ObstacleRole::static_obstacle, scenario::ObstacleType::parked_vehicle, 4.5,
        1.8, {scenario::exact_state({60.0, 0.0}, 0.0, 0.0, 0)}));
    scenario::PlanningProblem p = test::planning_problem(1, {0.0, 0.0}, 0.0, 15.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, deadline);
    g.orientation = scenario::RealRange::between(heading_lo, heading_hi);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{30.0, 2.0, {80.0, 0.0}, 0.0}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

const DashGrid kGrid{{0.6, 0.8, 1.0}, 5.0, 0.5, 12, 3'000'000};

/// find_dash on the scenario's problem from its initial state.
std::optional<std::vector<KsState>> dash_of(const scenario::Scenario& s, const DashGrid& grid,
                                            std::uint64_t* steps = nullptr) {
    const auto p = ford();
    const auto& problem = s.planning_problems().front();
    const int last = problem.goal_states.front().time.end;
    const auto world = prediction::Occupancy::build(s, 0, last + 1, {});
    const auto road = checks::DrivableArea::build(s, checks::RoadConfig{});
    const checks::PreparedGoal goal(problem, s);
    const curvilinear::CurvilinearFrame frame({{-50.0, 0.0}, {50.0, 0.0}, {150.0, 0.0}});
    const DashWorld w{world, road, goal, frame, {p.length, p.width, p.b_r}};
    const KsState start = centre_to_rear(p, 0.0, 0.0, 0.0, 15.0, 0.0);
    return find_dash(p, start, 0, last, s.dt(), grid, w, steps);
}

/// The dash as a solution: the initial state, then its states.
scenario::Solution solution_of(const scenario::Scenario& s, const std::vector<KsState>& dash) {
    const auto p = ford();
    scenario::PlanningProblemSolution sol;
    sol.planning_problem_id = 1;
    sol.vehicle_model = scenario::VehicleModel::KS;
    sol.vehicle_type = 1;
    sol.cost_function = scenario::CostFunction::TR1;
    sol.states.push_back(
        scenario::solution_state_of(p, centre_to_rear(p, 0.0, 0.0, 0.0, 15.0, 0.0), 0));
    sol.states[0].x = 0.0;
    sol.states[0].y = 0.0;
    for (std::size_t i = 0; i < dash.size(); ++i)
        sol.states.push_back(scenario::solution_state_of(p, dash[i], static_cast<int>(i) + 1));
    scenario::Solution out;
    out.scenario_id = s.meta().benchmark_id;
    out.problems.push_back(std::move(sol));
    return out;
}

/// Without the goal dashes no run of `plan` (retries included) is valid; with them the dash is.
void expect_solved_by_the_dash_only(const scenario::Scenario& s) {
    PlanConfig off = shipped();
    off.setup.planner.retry.goal_dash_accel_fractions.clear();
    EXPECT_FALSE(solve(s, off).judgement.verdict.valid());
    const Solved r = solve(s, shipped());
    ASSERT_TRUE(r.judgement.verdict.valid());
    EXPECT_EQ(r.retry, "goal_dash");
}

TEST(GoalDash, TheHoldPhaseSettlesOnItsOffsetWithinTheSteeringRate) {
    // Pure pursuit with ~1 s of lookahead: from the reference to 3.5 m left at 15 m/s it settles
    // within 0.05 m in 8 s and never steers faster than the rate bound.
    const auto p = ford();
    const curvilinear::CurvilinearFrame frame({{-20.0, 0.0}, {200.0, 0.0}, {420.0, 0.0}});
    KsState s{0.0, 0.0, 0.0, 15.0, 0.0};
    for (int k = 0; k < 80; ++k) {
        const KsInput u = hold_input(p, s, frame, 3.5, 0.0, 0.1);
        EXPECT_LE(std::abs(u.v_delta), p.v_delta_max + 1e-12) << k;
        EXPECT_NEAR(u.a, 0.0, 1e-12);  // fraction 0: no acceleration
        s = ks_integrate(p, s, u, 0.1);
    }
    EXPECT_NEAR(s.y, 3.5, 0.05);
    EXPECT_NEAR(s.psi, 0.0, 0.01);
    EXPECT_NEAR(s.v, 15.0, 1e-9);
}

TEST(GoalDash, TheTurnDrivesTheSteeringToItsTargetAtTheRateBound) {
    const auto p = ford();
    KsState s{0.0, 0.0, 0.0, 20.0, 0.0};
    const KsInput u = turn_input(p, s, -0.03, 1.0, 0.1);
    EXPECT_NEAR(u.v_delta, -0.3, 1e-12);  // 0.03 rad in one step: 0.3 rad/s, within 0.4
    EXPECT_GT(u.a, 0.0);
    EXPECT_LE(u.a, p.max_acceleration(20.0) + 1e-12);
    s.delta = -0.02;
    EXPECT_NEAR(turn_input(p, s, -0.1, 1.0, 0.1).v_delta, -0.99 * p.v_delta_max, 1e-12);
}

TEST(GoalDash, AnOvertakingCutsBackInWithTheGoalsHeading) {
    const scenario::Scenario s = overtaking(-0.5, -0.4, 60);
    const auto dash = dash_of(s, kGrid);
    ASSERT_TRUE(dash.has_value());
    const scenario::Solution sol = solution_of(s, *dash);
    const auto verdict = checks::check_solution(s, sol, kVehicles, {});
    EXPECT_TRUE(verdict.valid()) << (verdict.reasons.empty() ? "" : verdict.reasons.front());
    const auto& st = sol.problems.front().states;
    // It ends at its first goal state, past the parked car, cutting in at -0.5..-0.4 rad.
    EXPECT_GT(st.back().x, 62.0);
    EXPECT_LE(st.back().orientation, -0.4);
    EXPECT_GE(st.back().orientation, -0.5);
    for (std::size_t i = 0; i + 1 < st.size(); ++i)
        EXPECT_FALSE(st[i].orientation <= -0.4 && std::abs(st[i].y) <= 1.0 && st[i].x >= 65.0) << i;
}

TEST(GoalDash, TheStepLimitStopsTheSearchExactlyThere) {
    // The search is deterministic: with the limit at the steps the dash took it is found, one
    // step fewer and it is not; no limit finds the same dash.
    const scenario::Scenario s = overtaking(-0.5, -0.4, 60);
    std::uint64_t used = 0;
    const auto dash = dash_of(s, kGrid, &used);
    ASSERT_TRUE(dash.has_value());
    EXPECT_GT(used, dash->size());
    DashGrid exact = kGrid;
    exact.max_steps = used;
    std::uint64_t again = 0;
    const auto same = dash_of(s, exact, &again);
    ASSERT_TRUE(same.has_value());
    EXPECT_EQ(again, used);
    EXPECT_EQ(same->size(), dash->size());
    EXPECT_DOUBLE_EQ(same->back().x, dash->back().x);
    exact.max_steps = used - 1;
    EXPECT_FALSE(dash_of(s, exact, &again).has_value());
    EXPECT_EQ(again, used - 1);
    DashGrid unlimited = kGrid;
    unlimited.max_steps = 0;
    const auto free = dash_of(s, unlimited);
    ASSERT_TRUE(free.has_value());
    EXPECT_DOUBLE_EQ(free->back().y, dash->back().y);
}

TEST(GoalDash, NoneWhereTheGoalCannotBeReached) {
    // Heading back west within 3 s at 15 m/s: no dash turns that far (friction circle) in time.
    EXPECT_FALSE(dash_of(overtaking(3.0, 3.14, 30), kGrid).has_value());
    // The grid off: no dash.
    EXPECT_FALSE(dash_of(overtaking(-0.5, -0.4, 60), DashGrid{}).has_value());
}

TEST(GoalDash, TheLastRetryAfterEveryOtherRunFailed) {
    // The constructed cut-in, 0.4-0.5 rad across the lane: no run of the Frenet bundle gets
    // there (at -0.45..-0.3 rad, or with 1.5 s more, one does); the retry's dash does, and plan
    // reports it.
    const scenario::Scenario s = overtaking(-0.5, -0.4, 60);
    expect_solved_by_the_dash_only(s);
}

TEST(GoalDash, DeuB471SolvedByTheDash) {
    // DEU_B471-1: the goal strip (2.2 m wide) lies just past a parked car in the right lane,
    // heading within 0.17 rad of 0 where the lane heads 0.42, by step 50; an oncoming truck
    // (13.6 m) fills the left lane from step ~50. Every Frenet run reaches the strip at step
    // ~49, 1.1 m left of it, heading 0.36; the dash passes at 0.6-1 x the allowed acceleration
    // and cuts in at a constant curvature.
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const scenario::Scenario s =
        scenario::read_scenario(*dir / "noninteractive" / "DEU_B471-1_1_T-1.xml");
    expect_solved_by_the_dash_only(s);
}

}  // namespace
}  // namespace frenetix::planner
