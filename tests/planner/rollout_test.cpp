// The input-space rung's manoeuvres: the grid, the KS drive, and that tracking reproduces it.
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/rollout.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {
namespace {

VehicleParameters ford() {
    return load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
}

TEST(ManoeuvreGrid, EveryAccelerationWithTheSteeringTargetsSpreadEvenly) {
    const std::vector<double> a{-1.0, 0.0};
    const auto g = manoeuvre_grid(a, 5);
    ASSERT_EQ(g.size(), 10u);
    EXPECT_DOUBLE_EQ(g[0].accel_fraction, -1.0);
    EXPECT_DOUBLE_EQ(g[0].steer_fraction, -1.0);
    EXPECT_DOUBLE_EQ(g[2].steer_fraction, 0.0);
    EXPECT_DOUBLE_EQ(g[4].steer_fraction, 1.0);
    EXPECT_DOUBLE_EQ(g[5].accel_fraction, 0.0);
    const auto straight = manoeuvre_grid(a, 1);
    ASSERT_EQ(straight.size(), 2u);
    EXPECT_DOUBLE_EQ(straight[1].steer_fraction, 0.0);
    EXPECT_TRUE(manoeuvre_grid(a, 0).size() == 2u);  // 0 or 1: straight on only
}

TEST(DriveManoeuvre, FullBrakeStraightStopsAtTheClampedDecelerationAndStays) {
    const auto p = ford();
    Plan plan;
    drive_manoeuvre(p, {0, 0, 0, 10.0, 0.0}, {-1.0, 0.0}, 0.1, 31, plan);
    ASSERT_EQ(plan.size(), 31u);
    // clamp_input keeps 1 % inside a_max: 10 m/s / (0.99 a_max) = 0.878 s, then at rest.
    const double a = 0.99 * p.a_max;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        EXPECT_NEAR(plan.v[i], std::max(0.0, 10.0 - a * 0.1 * static_cast<double>(i)), 1e-6) << i;
        EXPECT_NEAR(plan.y[i], 0.0, 1e-12);
        EXPECT_NEAR(plan.theta[i], 0.0, 1e-12);
        EXPECT_GE(plan.v[i], -1e-12);
    }
    EXPECT_NEAR(plan.x.back(), 10.0 * 10.0 / (2 * a), 0.05);
}

TEST(DriveManoeuvre, SteeringTargetIsApproachedAtTheRateLimitAndTrackingReproducesIt) {
    const auto p = ford();
    const KsState start{0, 0, 0, 6.0, 0.5};
    Plan plan;
    drive_manoeuvre(p, start, {0.0, 1.0}, 0.1, 31, plan);
    // Left turn: the heading grows; curvature steps by at most the steering-rate limit.
    EXPECT_GT(plan.theta.back(), start.psi + 0.5);
    for (std::size_t i = 1; i < plan.size(); ++i) {
        const double d0 = std::atan(plan.kappa[i - 1] * p.wheelbase());
        const double d1 = std::atan(plan.kappa[i] * p.wheelbase());
        EXPECT_LE(d1 - d0, p.v_delta_max * 0.1 + 1e-9) << i;
        EXPECT_GE(d1 - d0, -1e-9) << i;
        EXPECT_LE(d1, p.delta_max + 1e-12);
    }
    std::vector<double> x(plan.size()), y(plan.size()), th(plan.size()), v(plan.size());
    simulate_tracking(p, start, plan.v, plan.kappa, 0.1, x, y, th, v);
    for (std::size_t i = 0; i < plan.size(); ++i) {
        EXPECT_NEAR(x[i], plan.x[i], 1e-6) << i;
        EXPECT_NEAR(y[i], plan.y[i], 1e-6) << i;
        EXPECT_NEAR(th[i], plan.theta[i], 1e-6) << i;
        EXPECT_NEAR(v[i], plan.v[i], 1e-6) << i;
    }
}

TEST(DriveManoeuvre, EveryGridManoeuvreIsKsFeasibleByTheChecker) {
    const auto p = ford();
    const std::vector<double> a{-1.0, -0.5, 0.0, 0.5};
    for (const Manoeuvre& m : manoeuvre_grid(a, 7)) {
        Plan plan;
        drive_manoeuvre(p, {3, 4, 0, 12.0, -0.7}, m, 0.1, 31, plan);
        std::vector<scenario::SolutionState> states;
        for (std::size_t i = 0; i < plan.size(); ++i) {
            scenario::SolutionState st;
            st.time = static_cast<int>(i);
            rear_to_centre(p, {plan.x[i], plan.y[i], 0, plan.v[i], plan.theta[i]}, st.x, st.y);
            st.orientation = plan.theta[i];
            st.velocity = plan.v[i];
            st.steering_angle = std::atan(plan.kappa[i] * p.wheelbase());
            states.push_back(st);
        }
        const auto v = checks::check_ks_trajectory(p, states, 0.1);
        EXPECT_TRUE(v.feasible) << m.accel_fraction << " " << m.steer_fraction << ": " << v.reason
                                << " at " << v.first_infeasible_time;
    }
}

}  // namespace
}  // namespace frenetix::planner
