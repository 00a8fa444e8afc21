#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polyline.hpp>

namespace frenetix {
namespace {

TEST(Angle, WrapToPiHandValues) {
    EXPECT_DOUBLE_EQ(wrap_to_pi(0.0), 0.0);
    EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), kPi);
    EXPECT_DOUBLE_EQ(wrap_to_pi(-kPi), kPi);  // one representation: (-pi, pi]
    EXPECT_DOUBLE_EQ(wrap_to_pi(3.0 * kPi / 2.0), -kPi / 2.0);
    EXPECT_NEAR(wrap_to_pi(7.0), 7.0 - kTwoPi, 1e-15);
    EXPECT_NEAR(wrap_to_pi(-7.0), -7.0 + kTwoPi, 1e-15);
}

TEST(Angle, SubtractOrientationsAsCommonroadIo) {
    // [-pi, pi): a half turn is -pi, not pi (unlike wrap_to_pi).
    EXPECT_NEAR(subtract_orientations(kPi, 0.0), -kPi, 1e-15);
    EXPECT_NEAR(subtract_orientations(0.5, 0.2), 0.3, 1e-15);
    EXPECT_NEAR(subtract_orientations(3.0, -3.0), 6.0 - kTwoPi, 1e-12);
    EXPECT_NEAR(subtract_orientations(-3.0, 3.0), kTwoPi - 6.0, 1e-12);
    // Below -3 pi fmod keeps the sign: -3.5 pi + 3 pi = -0.5 pi, minus pi.
    EXPECT_NEAR(subtract_orientations(-3.5 * kPi, 0.0), -1.5 * kPi, 1e-12);
}

TEST(Angle, WrapIsIdempotentAndPreservesDirection) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-100.0, 100.0);
    for (int i = 0; i < 10000; ++i) {
        const double a = u(rng);
        const double w = wrap_to_pi(a);
        EXPECT_GT(w, -kPi);
        EXPECT_LE(w, kPi);
        EXPECT_DOUBLE_EQ(wrap_to_pi(w), w);
        EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
        EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
        const double t = wrap_to_two_pi(a);
        EXPECT_GE(t, 0.0);
        EXPECT_LT(t, kTwoPi);
        EXPECT_NEAR(std::sin(t), std::sin(a), 1e-12);
    }
}

TEST(Polyline, LengthMeanAndArea) {
    const std::vector<Vec2> l{{0, 0}, {3, 4}, {3, 10}};
    EXPECT_DOUBLE_EQ(polyline_length(l), 11.0);
    EXPECT_DOUBLE_EQ(polyline_length(std::vector<Vec2>{{1, 1}}), 0.0);
    const std::vector<Vec2> r{{0, 2}, {3, 6}, {5, 10}};
    const auto m = pointwise_mean(l, r);
    EXPECT_EQ(m[1], (Vec2{3, 5}));
    EXPECT_EQ(m[2], (Vec2{4, 10}));
    EXPECT_THROW((void)pointwise_mean(l, std::vector<Vec2>{{0, 0}}), std::invalid_argument);
    const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_DOUBLE_EQ(signed_area(square), 4.0);
    const std::vector<Vec2> clockwise(square.rbegin(), square.rend());
    EXPECT_DOUBLE_EQ(signed_area(clockwise), -4.0);
}

TEST(Vec2, Operations) {
    const Vec2 a{1, 2};
    const Vec2 b{3, -1};
    EXPECT_EQ(a + b, (Vec2{4, 1}));
    EXPECT_EQ(a - b, (Vec2{-2, 3}));
    EXPECT_EQ(2.0 * a, (Vec2{2, 4}));
    EXPECT_DOUBLE_EQ(dot(a, b), 1.0);
    EXPECT_DOUBLE_EQ(cross(a, b), -7.0);
    EXPECT_DOUBLE_EQ(norm(Vec2{3, 4}), 5.0);
}

}  // namespace
}  // namespace frenetix
