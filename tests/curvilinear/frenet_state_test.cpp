// The exact Werling conversion against finite differences of converted positions, and the
// Cartesian -> Frenet state inverse, and the fast conversion against the plain Werling relations
// with trigonometry (a slow reference) on random states.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/curvilinear/frenet_state.hpp>

#include "reference_curves.hpp"

namespace frenetix::curvilinear {
namespace {

struct Motion {  // s(t), d(t) as cubic polynomials
    double s0, s1, s2, s3, d0, d1, d2, d3;
    FrenetState at(double t) const {
        return {s0 + s1 * t + s2 * t * t + s3 * t * t * t,
                s1 + 2 * s2 * t + 3 * s3 * t * t,
                2 * s2 + 6 * s3 * t,
                d0 + d1 * t + d2 * t * t + d3 * t * t * t,
                d1 + 2 * d2 * t + 3 * d3 * t * t,
                2 * d2 + 6 * d3 * t};
    }
};

Vec2 position(const CurvilinearFrame& f, const Motion& m, double t) {
    const FrenetState fs = m.at(t);
    Vec2 p{};
    EXPECT_EQ(f.to_cartesian(fs.s, fs.d, p), FrameStatus::ok);
    return p;
}

/// Compares the converted state with finite differences of positions along the motion; the
/// reference is sampled every `spacing` metres, so the chord geometry limits the agreement.
void check_against_finite_differences(const CurvilinearFrame& f, const Motion& m, double t_end) {
    const double h = 0.05;  // s; ~0.5 m of travel: several chords, so vertex kinks average out
    for (double t = 0.2; t < t_end; t += 0.37) {
        CartesianState c{};
        ASSERT_EQ(frenet_to_cartesian(f, m.at(t), c), StateStatus::ok);  // time-domain input
        const Vec2 pm = position(f, m, t - h), p0 = position(f, m, t), pp = position(f, m, t + h);
        EXPECT_NEAR(c.x, p0.x, 1e-12);
        const Vec2 vel = (1.0 / (2 * h)) * (pp - pm);
        const Vec2 acc = (1.0 / (h * h)) * (pp - 2.0 * p0 + pm);
        const double v_fd = norm(vel);
        EXPECT_NEAR(c.v, v_fd, 2e-3 * v_fd) << "t=" << t;
        EXPECT_NEAR(std::remainder(c.theta - std::atan2(vel.y, vel.x), 6.283185307179586), 0.0,
                    2e-3)
            << "t=" << t;
        EXPECT_NEAR(c.a, dot(acc, vel) / v_fd, 5e-2) << "t=" << t;
        EXPECT_NEAR(c.kappa, cross(vel, acc) / (v_fd * v_fd * v_fd), 2e-3) << "t=" << t;
    }
}

TEST(FrenetState, StraightReferenceMatchesHandDerivedValues) {
    const CurvilinearFrame f(test::straight_line(100.0, 0.5, 0.0));
    // d' = 0.1 on a straight: heading atan(0.1), speed s_dot * sqrt(1.01).
    FrenetStateArc in{10.0, 10.0, 0.0, 1.0, 0.1, 0.0};
    CartesianState c{};
    ASSERT_EQ(frenet_to_cartesian(f, in, c), StateStatus::ok);
    EXPECT_NEAR(c.theta, std::atan(0.1), 1e-12);
    EXPECT_NEAR(c.v, 10.0 * std::sqrt(1.01), 1e-12);
    EXPECT_NEAR(c.kappa, 0.0, 1e-12);
    EXPECT_NEAR(c.a, 0.0, 1e-12);
    // On a circle of radius R, driving at offset d along it: v = s_dot (1 - d/R), kappa = 1/(R-d).
    const double r = 50.0;
    const CurvilinearFrame circle(test::circle_arc(r, 2.0, 0.25));
    FrenetStateArc on_circle{30.0, 8.0, 0.0, 2.0, 0.0, 0.0};
    ASSERT_EQ(frenet_to_cartesian(circle, on_circle, c), StateStatus::ok);
    EXPECT_NEAR(c.v, 8.0 * (1.0 - 2.0 / r), 1e-4);
    EXPECT_NEAR(c.kappa, 1.0 / (r - 2.0), 1e-5);
    EXPECT_NEAR(c.a, 0.0, 1e-4);  // constant speed along a circle
}

TEST(FrenetState, AgreesWithFiniteDifferencesOnCircles) {
    for (double r : {20.0, 60.0, 1000.0}) {
        SCOPED_TRACE(r);
        const CurvilinearFrame f(test::circle_arc(r, std::min(2.5, 300.0 / r), 0.1));
        check_against_finite_differences(f, {5.0, 9.0, 0.4, -0.02, -1.0, 0.5, -0.1, 0.01}, 4.0);
    }
}

TEST(FrenetState, AgreesWithFiniteDifferencesOnClothoid) {
    const CurvilinearFrame f(test::clothoid(1.0 / 3000.0, 120.0, 0.1));
    check_against_finite_differences(f, {10.0, 12.0, 0.5, -0.05, 1.5, -0.6, 0.1, -0.005}, 5.0);
}

TEST(FrenetState, CartesianToFrenetIsTheInverse) {
    const CurvilinearFrame f(test::clothoid(1.0 / 3000.0, 120.0, 0.25));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> us(5.0, f.length() - 5.0), ud(-4.0, 4.0), udp(-0.3, 0.3),
        udpp(-0.05, 0.05), usd(0.5, 30.0), usdd(-5.0, 3.0);
    for (int i = 0; i < 5000; ++i) {
        const FrenetStateArc in{us(rng), usd(rng), usdd(rng), ud(rng), udp(rng), udpp(rng)};
        CartesianState c{};
        ASSERT_EQ(frenet_to_cartesian(f, in, c), StateStatus::ok);
        FrenetStateArc back{};
        ASSERT_EQ(cartesian_to_frenet(f, c, back), StateStatus::ok);
        EXPECT_NEAR(back.s, in.s, 1e-7);
        EXPECT_NEAR(back.d, in.d, 1e-7);
        EXPECT_NEAR(back.d_prime, in.d_prime, 1e-7);
        EXPECT_NEAR(back.d_pprime, in.d_pprime, 1e-6);
        EXPECT_NEAR(back.s_dot, in.s_dot, 1e-6 * in.s_dot);
        EXPECT_NEAR(back.s_ddot, in.s_ddot, 1e-6);
    }
}

TEST(FrenetState, TimeAndArcFormsRoundTrip) {
    const FrenetState t{3.0, 7.0, -0.5, 1.0, 0.35, -0.2};
    FrenetStateArc a{};
    ASSERT_EQ(to_arc_form(t, a), StateStatus::ok);
    EXPECT_DOUBLE_EQ(a.d_prime, 0.05);
    const FrenetState back = to_time_form(a);
    EXPECT_NEAR(back.d_dot, t.d_dot, 1e-15);
    EXPECT_NEAR(back.d_ddot, t.d_ddot, 1e-15);
    EXPECT_EQ(to_arc_form({0, 0.0, 0, 1.0, 0.2, 0}, a), StateStatus::low_speed);
    EXPECT_EQ(to_arc_form({0, -1.0, 0, 1.0, 0.2, 0}, a), StateStatus::reverse);
}

TEST(FrenetState, ReverseHeadingAndOutOfDomain) {
    const CurvilinearFrame f(test::straight_line(100.0, 0.5, 0.0));
    FrenetStateArc out{};
    EXPECT_EQ(cartesian_to_frenet(f, {50.0, -3.0, 3.1, 5.0, 0.0, 0.0}, out), StateStatus::reverse);
    EXPECT_EQ(cartesian_to_frenet(f, {50.0, 40.0, 0.0, 5.0, 0.0, 0.0}, out),
              StateStatus::out_of_domain);
    CartesianState c{};
    EXPECT_EQ(frenet_to_cartesian(f, FrenetStateArc{150.0, 1.0, 0.0, 0.0, 0.0, 0.0}, c),
              StateStatus::out_of_domain);
}

/// The straightforward Werling relations with trigonometry, for the fast path to be checked
/// against.
curvilinear::CartesianState slow_reference(const curvilinear::CurvilinearFrame& f,
                                           const curvilinear::FrenetStateArc& in) {
    const auto r = f.at(in.s);
    Vec2 p{};
    EXPECT_EQ(f.to_cartesian(in.s, in.d, p), curvilinear::FrameStatus::ok);
    const double q = 1.0 - r.kappa * in.d;
    const double delta = std::atan2(in.d_prime, q);
    const double cd = std::cos(delta), td = std::tan(delta);
    const double kappa =
        ((in.d_pprime + (r.kappa * in.d_prime + r.dkappa * in.d) * td) * cd * cd / q + r.kappa) *
        cd / q;
    curvilinear::CartesianState c;
    c.x = p.x;
    c.y = p.y;
    c.theta = r.theta + delta;
    c.kappa = kappa;
    c.v = in.s_dot * q / cd;
    c.a = in.s_ddot * q / cd +
          in.s_dot * in.s_dot / cd *
              (q * td * (kappa * q / cd - r.kappa) - (r.dkappa * in.d + r.kappa * in.d_prime));
    return c;
}

TEST(FrenetState, FastConversionMatchesTheSlowWerlingRelations) {
    // A reference with varying curvature so every term of the relations matters.
    std::vector<Vec2> pts;
    double th = 0.0;
    Vec2 p{0.0, 0.0};
    for (int i = 0; i <= 800; ++i) {
        pts.push_back(p);
        const double kappa = 0.02 * std::sin(i * 0.01);
        th += kappa * 0.5;
        p += 0.5 * Vec2{std::cos(th), std::sin(th)};
    }
    const curvilinear::CurvilinearFrame f(pts);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> us(5.0, f.length() - 5.0), ud(-5.0, 5.0), udp(-0.4, 0.4),
        udpp(-0.1, 0.1), usd(0.0, 30.0), usdd(-8.0, 4.0);
    for (int i = 0; i < 10000; ++i) {
        const curvilinear::FrenetStateArc in{us(rng), usd(rng), usdd(rng),
                                             ud(rng), udp(rng), udpp(rng)};
        curvilinear::CartesianState fast{};
        ASSERT_EQ(curvilinear::frenet_to_cartesian(f, in, fast), curvilinear::StateStatus::ok);
        const auto slow = slow_reference(f, in);
        ASSERT_NEAR(fast.x, slow.x, 1e-9);
        ASSERT_NEAR(fast.y, slow.y, 1e-9);
        ASSERT_NEAR(fast.theta, slow.theta, 1e-12);
        ASSERT_NEAR(fast.v, slow.v, 1e-9 * std::max(1.0, slow.v));
        ASSERT_NEAR(fast.a, slow.a, 1e-9 * std::max(1.0, std::abs(slow.a)));
        ASSERT_NEAR(fast.kappa, slow.kappa, 1e-12);
    }
}

}  // namespace
}  // namespace frenetix::curvilinear
