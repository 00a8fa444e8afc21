#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>

namespace frenetix::checks {
namespace {

class Ks : public ::testing::TestWithParam<int> {
  protected:
    VehicleParameters p = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", GetParam());
};

TEST_P(Ks, ConstraintsHandValues) {
    EXPECT_DOUBLE_EQ(ks_steering_rate(p, 0.0, 1.0), p.v_delta_max);  // clipped
    EXPECT_DOUBLE_EQ(ks_steering_rate(p, p.delta_max, 0.1), 0.0);    // at the limit
    EXPECT_DOUBLE_EQ(ks_steering_rate(p, p.delta_max, -0.1), -0.1);  // back off it
    EXPECT_DOUBLE_EQ(ks_acceleration(p, 2.0 * p.v_switch, 20.0), 0.5 * p.a_max);
    EXPECT_DOUBLE_EQ(ks_acceleration(p, 2.0 * p.v_switch, -20.0), -p.a_max);  // braking stays
    EXPECT_DOUBLE_EQ(ks_acceleration(p, p.v_max, 1.0), 0.0);
}

TEST_P(Ks, IntegrationMatchesClosedFormOnACircle) {
    // Constant steering angle and speed: a circle of radius l / tan(delta) about the rear axle.
    const double delta = 0.2, v = 8.0, dt = 0.1;
    const KsState s0{0.0, 0.0, delta, v, 0.0};
    const KsState s1 = ks_integrate(p, s0, {0.0, 0.0}, dt);
    const double w = v * std::tan(delta) / p.wheelbase(), r = v / w;
    EXPECT_NEAR(s1.psi, w * dt, 1e-12);
    EXPECT_NEAR(s1.x, r * std::sin(w * dt), 1e-9);
    EXPECT_NEAR(s1.y, r * (1.0 - std::cos(w * dt)), 1e-9);
    double cx = 0, cy = 0;
    rear_to_centre(p, centre_to_rear(p, 3.0, 4.0, 0.0, 1.0, 0.7), cx, cy);
    EXPECT_NEAR(cx, 3.0, 1e-12);
    EXPECT_NEAR(cy, 4.0, 1e-12);
}

/// Centre states of a trajectory driven by the KS model with the given inputs.
std::vector<scenario::SolutionState> drive(const VehicleParameters& p,
                                           const std::vector<KsInput>& inputs, double dt,
                                           bool clip = true) {
    KsState s = centre_to_rear(p, 10.0, 5.0, 0.0, 10.0, 0.3);
    std::vector<scenario::SolutionState> out;
    auto emit = [&](int k) { out.push_back(scenario::solution_state_of(p, s, k)); };
    emit(0);
    VehicleParameters loose = p;
    if (!clip) {
        loose.v_delta_min = -10.0;
        loose.v_delta_max = 10.0;
    }
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        s = ks_integrate(loose, s, inputs[k], dt, 50);
        emit(static_cast<int>(k) + 1);
    }
    return out;
}

TEST_P(Ks, TrajectoriesDrivenByTheModelAreFeasible) {
    std::mt19937 rng(static_cast<unsigned>(GetParam()));
    std::uniform_real_distribution<double> vd(-0.3, 0.3), acc(-3.0, 2.0);
    std::vector<KsInput> inputs;
    for (int k = 0; k < 40; ++k)
        inputs.push_back({vd(rng), acc(rng)});
    const auto states = drive(p, inputs, 0.1);
    const TrajectoryVerdict t = check_ks_trajectory(p, states, 0.1);
    EXPECT_TRUE(t.feasible) << t.reason;
    // The reconstructed inputs are the ones that drove it.
    const PairVerdict first = check_ks_pair(p, states[0], states[1], 0.1);
    EXPECT_NEAR(first.input.v_delta, inputs[0].v_delta, 1e-4);
    EXPECT_NEAR(first.input.a, inputs[0].a, 1e-4);
}

TEST_P(Ks, SteeringFasterThanTheLimitIsInfeasibleAtThatStep) {
    // The checker compares only x, y and heading of the next state, never its steering angle, so
    // a steering rate counts as too fast once the heading it produces is out of reach: at
    // 10 m/s, 2x the 0.4 rad/s limit for one step misses the heading by ~0.008 rad (< 0.03,
    // accepted, as by the public checker), 5x by ~0.033 rad (rejected).
    std::vector<KsInput> inputs(20, KsInput{0.1, 0.0});
    inputs[7].v_delta = 0.8;
    EXPECT_TRUE(check_ks_trajectory(p, drive(p, inputs, 0.1, /*clip=*/false), 0.1).feasible);
    inputs[7].v_delta = 2.0;
    const auto states = drive(p, inputs, 0.1, /*clip=*/false);
    const TrajectoryVerdict t = check_ks_trajectory(p, states, 0.1);
    EXPECT_FALSE(t.feasible);
    EXPECT_EQ(t.first_infeasible_time, 7) << t.reason;
    EXPECT_NEAR(check_ks_pair(p, states[7], states[8], 0.1).input.v_delta, p.v_delta_max, 1e-9);
}

TEST_P(Ks, PositionJumpIsInfeasible) {
    auto states = drive(p, std::vector<KsInput>(10, KsInput{0.0, 0.5}), 0.1);
    for (std::size_t k = 5; k < states.size(); ++k)
        states[k].y += 0.05;  // sideways by 5 cm
    const TrajectoryVerdict t = check_ks_trajectory(p, states, 0.1);
    EXPECT_FALSE(t.feasible);
    EXPECT_EQ(t.first_infeasible_time, 4);
    EXPECT_NE(t.reason.find("not reachable"), std::string::npos) << t.reason;
}

INSTANTIATE_TEST_SUITE_P(Types, Ks, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace frenetix::checks
