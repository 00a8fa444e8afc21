// The solution checker's rules and TR1 on hand-built solutions for a straight two-lane road.
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/tr1.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/scenario_error.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

using scenario::SolutionState;

const std::filesystem::path kVehicles = FRENETIX_TEST_CONFIG_DIR "/vehicles";

scenario::Scenario road(bool with_car) {
    return test::straight_road_scenario(with_car);
}

/// A KS1 solution driven by the KS model from the initial state with the given inputs.
scenario::Solution driven(const std::vector<KsInput>& inputs, double v0 = 10.0, double psi0 = 0.0,
                          bool clip = true) {
    VehicleParameters p = load_vehicle(kVehicles, 1);
    if (!clip)
        p.v_delta_max = 10.0, p.v_delta_min = -10.0;
    KsState s = centre_to_rear(p, 10.0, 0.0, 0.0, v0, psi0);
    scenario::PlanningProblemSolution pp;
    pp.planning_problem_id = 7;
    auto emit = [&](int k) { pp.states.push_back(scenario::solution_state_of(p, s, k)); };
    emit(0);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        s = ks_integrate(p, s, inputs[k], 0.1, 20);
        emit(static_cast<int>(k) + 1);
    }
    scenario::Solution sol;
    sol.scenario_id = "ZAM_CheckTest-1_1_T-1";
    sol.problems.push_back(pp);
    return sol;
}

std::string joined(const SolutionVerdict& v) {
    std::string all;
    for (const auto& r : v.reasons)
        all += r + "\n";
    return all;
}

TEST(SolutionChecker, ConstantSpeedOnTheLaneCentreIsValidWithZeroTr1) {
    const auto s = road(false);
    const auto sol = driven(std::vector<KsInput>(100));  // 10 m/s straight: x = 10 + k
    const SolutionVerdict v = check_solution(s, sol, kVehicles, RoadConfig{});
    EXPECT_TRUE(v.valid()) << joined(v);
    const auto c = costs::compute_tr1(s, sol.problems[0].states, 1.674, costs::Tr1Weights{});
    ASSERT_TRUE(c.computed) << c.reason;
    EXPECT_NEAR(c.jerk_lon, 0.0, 1e-9);
    EXPECT_NEAR(c.steering_rate, 0.0, 1e-12);
    EXPECT_NEAR(c.lane_center, 0.0, 1e-12);
    EXPECT_NEAR(c.distance_obstacles, 0.0, 1e-12);
    EXPECT_NEAR(c.total, 0.0, 1e-9);
}

TEST(SolutionChecker, CollisionNamesTheObstacleAndStep) {
    const auto s = road(true);
    const SolutionVerdict v =
        check_solution(s, driven(std::vector<KsInput>(100)), kVehicles, RoadConfig{});
    EXPECT_FALSE(v.collision_free);
    EXPECT_TRUE(v.initial_state && v.on_road && v.feasible && v.all_problems_solved);
    // Ego front 10 + k + 2.149 meets the car's rear 60 - 2.25 at k >= 45.6: step 46.
    EXPECT_NE(joined(v).find("collision with obstacle 50 at time step 46"), std::string::npos)
        << joined(v);
    EXPECT_FALSE(v.valid());
}

// An obstacle known only by its initial state (an interactive snapshot, a vehicle SUMO had for
// one step) is there at that step and at no other, as the public checker has it (no
// prediction, no occupancy): driving through where it stood is no collision, standing on it
// at its step is.
TEST(SolutionChecker, AnObstacleWithOnlyAnInitialStateIsThereAtItsStepOnly) {
    // Turned 0.01 rad: the checker's window query misses a box at exactly 0 (see below).
    auto with_snapshot = [](Vec2 at) {
        auto d = road(false).data();
        d.obstacles.push_back(scenario::rectangle_obstacle(
            51, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car, 4.5, 1.8,
            {scenario::exact_state(at, 0.01, 0.0, 0)}));
        return scenario::Scenario::create(std::move(d));
    };
    const auto sol = driven(std::vector<KsInput>(100));
    const SolutionVerdict through = check_solution(with_snapshot({40, 0}), sol, kVehicles, {});
    EXPECT_TRUE(through.valid()) << joined(through);
    const SolutionVerdict on = check_solution(with_snapshot({12, 0}), sol, kVehicles, {});
    EXPECT_NE(joined(on).find("collision with obstacle 51 at time step 0"), std::string::npos)
        << joined(on);
    // TR1's distance term sees it only at step 0 too (15 m ahead): as one recorded there then and
    // far off the road from step 1.
    auto d = road(false).data();
    std::vector<scenario::State> gone{scenario::exact_state({25, 0}, 0.01, 0.0, 0)};
    for (int k = 1; k <= 100; ++k)
        gone.push_back(scenario::exact_state({40, 1000}, 0.01, 0.0, k));
    d.obstacles.push_back(scenario::rectangle_obstacle(51, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, 4.5, 1.8,
                                                       std::move(gone)));
    const auto leaves = scenario::Scenario::create(std::move(d));
    const auto c = costs::compute_tr1(with_snapshot({25, 0}), sol.problems[0].states, 1.674,
                                      costs::Tr1Weights{});
    const auto c_leaves =
        costs::compute_tr1(leaves, sol.problems[0].states, 1.674, costs::Tr1Weights{});
    ASSERT_TRUE(c.computed && c_leaves.computed) << c.reason << c_leaves.reason;
    EXPECT_GT(c.distance_obstacles, 0.0);
    EXPECT_NEAR(c.distance_obstacles, c_leaves.distance_obstacles, 1e-12);
}

TEST(SolutionChecker, LeavingTheRoad) {
    const auto s = road(false);
    // Heading 0.06 rad off the lane (within the 0.1 rad start tolerance): y grows 0.06 m/step.
    const SolutionVerdict v =
        check_solution(s, driven(std::vector<KsInput>(100), 10.0, 0.06), kVehicles, RoadConfig{});
    EXPECT_FALSE(v.on_road);
    EXPECT_TRUE(v.initial_state && v.feasible) << joined(v);
    EXPECT_NE(joined(v).find("leaves the road at time step"), std::string::npos);
}

TEST(SolutionChecker, SteeringTooFast) {
    const auto s = road(false);
    std::vector<KsInput> inputs(100);
    inputs[50].v_delta = 2.0;   // 5x the limit for one step ...
    inputs[51].v_delta = -2.0;  // ... and straight back
    const SolutionVerdict v =
        check_solution(s, driven(inputs, 10.0, 0.0, false), kVehicles, RoadConfig{});
    EXPECT_FALSE(v.feasible);
    EXPECT_NE(joined(v).find("time step 50 -> 51"), std::string::npos) << joined(v);
}

TEST(SolutionChecker, GoalNotReachedAndWrongStart) {
    const auto s = road(false);
    const SolutionVerdict slow =
        check_solution(s, driven(std::vector<KsInput>(100), 5.0), kVehicles, RoadConfig{});
    EXPECT_FALSE(slow.goal_reached);   // x reaches 59.5 only
    EXPECT_FALSE(slow.initial_state);  // 5 m/s vs 10 m/s: beyond the 2 m/s tolerance
    auto shifted = driven(std::vector<KsInput>(100));
    for (auto& st : shifted.problems[0].states)
        st.x += 1.0;
    const SolutionVerdict off = check_solution(s, shifted, kVehicles, RoadConfig{});
    EXPECT_FALSE(off.initial_state);
    EXPECT_TRUE(off.goal_reached && off.feasible && off.on_road);
    EXPECT_NE(joined(off).find("first state differs from the initial state: position"),
              std::string::npos);
}

TEST(SolutionChecker, InputErrorsAndUnsolvedProblems) {
    const auto s = road(false);
    auto wrong_id = driven(std::vector<KsInput>(10));
    wrong_id.scenario_id = "ZAM_Other-1_1_T-1";
    EXPECT_THROW((void)check_solution(s, wrong_id, kVehicles, RoadConfig{}), ScenarioError);
    auto st = driven(std::vector<KsInput>(10));
    st.problems[0].vehicle_model = scenario::VehicleModel::ST;
    EXPECT_THROW((void)check_solution(s, st, kVehicles, RoadConfig{}), std::invalid_argument);
    auto other = driven(std::vector<KsInput>(100));
    other.problems[0].planning_problem_id = 8;
    const SolutionVerdict v = check_solution(s, other, kVehicles, RoadConfig{});
    EXPECT_FALSE(v.all_problems_solved);
    EXPECT_NE(joined(v).find("planning problem 7 is not solved"), std::string::npos);
}

TEST(Tr1Cost, DistanceToAnObstacleAheadByHand) {
    // A slightly rotated parked car (orientation != 0, so the checker's query sees it) 90 m
    // ahead on the ego's lane; the ego drives at 10 m/s on the centre line for 31 states.
    scenario::ScenarioData d = road(false).data();
    scenario::Obstacle o;
    o.id = 60;
    o.role = scenario::ObstacleRole::static_obstacle;
    o.type = scenario::ObstacleType::parked_vehicle;
    o.shape = {scenario::Rectangle{4.5, 1.8, {}, 0.0}};
    scenario::State st;
    st.position = {100.0, 0.0};
    st.orientation = scenario::RealRange::of(0.01);
    st.time = scenario::StepRange::of(0);
    o.initial_state = st;
    d.obstacles.push_back(o);
    const auto s = scenario::Scenario::create(std::move(d));
    const auto sol = driven(std::vector<KsInput>(30));
    const auto c = costs::compute_tr1(s, sol.problems[0].states, 1.674, costs::Tr1Weights{});
    ASSERT_TRUE(c.computed) << c.reason;
    std::vector<double> expected;
    for (int k = 0; k <= 30; ++k) {
        expected.push_back(std::exp(-0.2 * (100.0 - (10.0 + k) - 1.674 / 2.5)));
    }
    EXPECT_NEAR(c.distance_obstacles, costs::simpson(expected, 0.1), 1e-6);
    EXPECT_NEAR(c.total, 8.0 * c.distance_obstacles + 0.01 * c.jerk_lon, 1e-9);
}

}  // namespace
}  // namespace frenetix::checks
