// TR1 building blocks against hand-derived values (and numpy/scipy semantics).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/costs/tr1.hpp>

namespace frenetix::costs {
namespace {

TEST(Tr1, SimpsonOddEvenAndTwoSamples) {
    // Odd count: exact for cubics. x^2 on [0, 2] with h = 0.5: 8/3.
    std::vector<double> sq;
    for (int i = 0; i <= 4; ++i)
        sq.push_back(0.25 * i * i);
    EXPECT_NEAR(simpson(sq, 0.5), 8.0 / 3.0, 1e-14);
    // Even count (scipy >= 1.11): [1, 2, 3, 4] -> 4 + (20 + 24 - 2) / 12 = 7.5 (exact, linear).
    EXPECT_NEAR(simpson(std::vector<double>{1, 2, 3, 4}, 1.0), 7.5, 1e-14);
    // [0, 1, 4, 9] (x^2 at 0..3): 8/3 + 76/12 = 9, exact for quadratics.
    EXPECT_NEAR(simpson(std::vector<double>{0, 1, 4, 9}, 1.0), 9.0, 1e-14);
    EXPECT_NEAR(simpson(std::vector<double>{2, 4}, 0.5), 1.5, 1e-15);
    EXPECT_EQ(simpson(std::vector<double>{5}, 0.1), 0.0);
}

TEST(Tr1, GradientLikeNumpy) {
    const auto g = gradient(std::vector<double>{1, 2, 4, 7, 11}, 1.0);
    EXPECT_EQ(g, (std::vector<double>{1.0, 1.5, 2.5, 3.5, 4.0}));
}

TEST(Tr1, SavgolReproducesCubicsAndSmoothsNoise) {
    std::vector<double> cubic;
    for (int i = 0; i < 31; ++i) {
        const double t = 0.1 * i;
        cubic.push_back(2.0 + 3.0 * t - t * t + 0.5 * t * t * t);
    }
    const auto f = savgol_filter(cubic, 11, 3);
    for (std::size_t i = 0; i < cubic.size(); ++i)
        EXPECT_NEAR(f[i], cubic[i], 1e-9) << i;
    // Hand value: window 5, order 1 (moving linear fit) at the centre = the window's mean.
    const std::vector<double> y{0, 1, 5, 1, 0, 3, 3};
    const auto g = savgol_filter(y, 5, 1);
    EXPECT_NEAR(g[2], 7.0 / 5.0, 1e-12);
    EXPECT_NEAR(g[3], 10.0 / 5.0, 1e-12);
    EXPECT_THROW((void)savgol_filter(y, 4, 1), std::invalid_argument);
}

TEST(Tr1, CleanupRemovesJumpsAndKeepsTheRest) {
    // 10 m/s; at k = 3 the series jumps by +5 m (a switch of coordinate system).
    const std::vector<double> s{0.0, 1.0, 2.0, 8.0, 9.0, 10.0};
    const auto c = cleanup_discontinuities(s, 10.0, 0.1);
    EXPECT_EQ(c, (std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0, 5.0}));
}

TEST(Tr1, PartialCostsHandValues) {
    // SR: steering 0, 0.1, 0.2 at dt 0.1: rates 1, 1 -> simpson of [1, 1] (trapezoid) = 0.1.
    EXPECT_NEAR(steering_rate_cost(std::vector<double>{0.0, 0.1, 0.2}, 0.1), 0.1, 1e-12);
    // LC: constant offset 0.5 over 3 samples (0.2 s): 0.25 * 0.2.
    EXPECT_NEAR(lane_center_cost(std::vector<double>{0.5, 0.5, 0.5}, 0.1), 0.05, 1e-15);
    // D: nothing ahead costs 0; a car 0 m ahead at every step costs 1 per second.
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(distance_to_obstacles_cost(std::vector<double>{inf, inf, inf}, 0.1), 0.0);
    EXPECT_NEAR(distance_to_obstacles_cost(std::vector<double>{0.0, 0.0, 0.0}, 0.1), 0.2, 1e-15);
    EXPECT_NEAR(distance_to_obstacles_cost(std::vector<double>{5.0, 5.0, 5.0}, 0.1),
                0.2 * std::exp(-1.0), 1e-15);
}

TEST(Tr1, LongitudinalJerkIsZeroAtConstantSpeedAndIgnoresFrameSwitches) {
    std::vector<double> s;
    for (int i = 0; i < 31; ++i)
        s.push_back(3.0 + 12.0 * 0.1 * i);
    EXPECT_NEAR(longitudinal_jerk_cost(s, 12.0, 0.1), 0.0, 1e-9);
    // A smooth profile with a 20 m jump in the middle: the jump sample is replaced by the linear
    // prediction s[19] + (s[19] - s[18]) / dt * dt and every later sample shifts with it, so the
    // cleaned series differs from the smooth one by that prediction error only.
    std::vector<double> smooth, jumped;
    for (int i = 0; i < 41; ++i) {
        const double t = 0.1 * i;
        smooth.push_back(10.0 * t + 0.3 * std::sin(t));
        jumped.push_back(smooth.back() + (i >= 20 ? 20.0 : 0.0));
    }
    const auto cleaned = cleanup_discontinuities(jumped, 10.3, 0.1);
    const double predicted = 2.0 * smooth[19] - smooth[18];
    const double shift = predicted - smooth[20];
    for (std::size_t i = 0; i < 20; ++i)
        EXPECT_NEAR(cleaned[i], smooth[i], 1e-12);
    for (std::size_t i = 20; i < 41; ++i)
        EXPECT_NEAR(cleaned[i], smooth[i] + shift, 1e-9) << i;
    EXPECT_LT(std::abs(shift), 0.01);  // second order: s_ddot dt^2
    // Without any jump the cost is the smooth one; with it, only the prediction error's kink adds.
    const double a = longitudinal_jerk_cost(smooth, 10.3, 0.1);
    std::vector<double> shifted = smooth;
    for (std::size_t i = 20; i < 41; ++i)
        shifted[i] += shift;
    EXPECT_NEAR(longitudinal_jerk_cost(jumped, 10.3, 0.1),
                longitudinal_jerk_cost(shifted, 10.3, 0.1), 1e-9);
    EXPECT_GT(a, 0.0);
}

}  // namespace
}  // namespace frenetix::costs
