// Property tests of the curvilinear frame: round trips, curvature of sampled circles, domain.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/curvilinear/frame.hpp>

#include "reference_curves.hpp"

namespace frenetix::curvilinear {

void PrintTo(FrameStatus s, std::ostream* os) {
    *os << to_string(s);
}

namespace {

/// Draws points (s, d) inside the domain, maps them to Cartesian and back.
double worst_round_trip(const CurvilinearFrame& f, double d_max, int samples, int seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> us(0.0, f.length());
    std::uniform_real_distribution<double> ud(-d_max, d_max);
    double worst = 0.0;
    int ok = 0;
    for (int i = 0; i < samples; ++i) {
        const double s = us(rng);
        const double d = ud(rng);
        Vec2 p{};
        if (f.to_cartesian(s, d, p) != FrameStatus::ok)
            continue;
        const FrenetPoint fp = f.to_frenet(p);
        EXPECT_EQ(fp.status, FrameStatus::ok) << "s=" << s << " d=" << d;
        if (fp.status != FrameStatus::ok)
            continue;
        Vec2 back{};
        EXPECT_EQ(f.to_cartesian(fp.s, fp.d, back), FrameStatus::ok);
        worst = std::max(worst, distance(p, back));
        worst = std::max(worst, std::abs(fp.s - s) + std::abs(fp.d - d));
        ++ok;
    }
    EXPECT_GT(ok, samples / 2);
    return worst;
}

TEST(Frame, StraightRoundTripAndChannels) {
    const CurvilinearFrame f(test::straight_line(200.0, 0.5));
    EXPECT_NEAR(f.length(), 200.0, 1e-9);
    EXPECT_LT(f.max_abs_kappa(), 1e-9);
    EXPECT_NEAR(f.theta()[10], 0.3, 1e-12);
    EXPECT_LT(worst_round_trip(f, 19.9, 20000, 1), 1e-6);
    // Hand-derived: the point 10 m along and 2 m to the left.
    Vec2 p{};
    ASSERT_EQ(f.to_cartesian(10.0, 2.0, p), FrameStatus::ok);
    EXPECT_NEAR(p.x, 5.0 + 10.0 * std::cos(0.3) - 2.0 * std::sin(0.3), 1e-12);
    EXPECT_NEAR(p.y, -3.0 + 10.0 * std::sin(0.3) + 2.0 * std::cos(0.3), 1e-12);
}

TEST(Frame, CircleCurvatureAndRoundTrip) {
    for (double r : {20.0, 50.0, 100.0, 300.0, 1000.0}) {
        SCOPED_TRACE(r);
        const double angle = std::min(2.0, 400.0 / r);
        const CurvilinearFrame f(test::circle_arc(r, angle, 0.5));
        for (std::size_t i = 1; i + 1 < f.size(); ++i) {
            ASSERT_NEAR(f.kappa()[i] * r, 1.0, 1e-3) << i;
            ASSERT_NEAR(f.dkappa()[i], 0.0, 1e-6);
        }
        // Inside the domain: outer side up to the lateral limit, inner side up to (1 - min_q) r.
        const double d_max = std::min(19.9, 0.89 * r);
        EXPECT_LT(worst_round_trip(f, d_max, 20000, 2), 1e-6);
    }
}

TEST(Frame, ClothoidRoundTrip) {
    // kappa = s / 5000 after 20 m of straight: 0.02 1/m (R = 50 m) after 100 m, 1 rad of turn.
    const CurvilinearFrame f(test::clothoid(1.0 / 5000.0, 100.0, 0.5));
    for (std::size_t i = 50; i + 1 < f.size(); i += 10) {
        EXPECT_NEAR(f.kappa()[i], (f.s()[i] - 20.0) / 5000.0, 1e-5) << i;
        EXPECT_NEAR(f.dkappa()[i], 1.0 / 5000.0, 1e-6) << i;
    }
    EXPECT_LT(worst_round_trip(f, 19.9, 20000, 3), 1e-6);
}

TEST(Frame, OutOfDomainIsReported) {
    const CurvilinearFrame f(test::straight_line(100.0, 0.5, 0.0));  // x from 5 to 105, y = -3
    EXPECT_EQ(f.to_frenet({0.0, -3.0}).status, FrameStatus::before_start);
    EXPECT_EQ(f.to_frenet({110.0, -2.0}).status, FrameStatus::beyond_end);
    EXPECT_EQ(f.to_frenet({50.0, 30.0}).status, FrameStatus::too_far_lateral);
    EXPECT_EQ(f.to_frenet({5000.0, 30.0}).status, FrameStatus::too_far_lateral);
    EXPECT_EQ(f.to_frenet({NAN, 0.0}).status, FrameStatus::not_finite);
    Vec2 p{};
    EXPECT_EQ(f.to_cartesian(-0.1, 0.0, p), FrameStatus::before_start);
    EXPECT_EQ(f.to_cartesian(100.1, 0.0, p), FrameStatus::beyond_end);
    EXPECT_EQ(f.to_cartesian(50.0, 20.5, p), FrameStatus::too_far_lateral);
    EXPECT_EQ(f.to_frenet({50.0, 5.0}).status, FrameStatus::ok);
}

TEST(Frame, StationPlacesOffsetsAsEvaluateAndRejectsNonFiniteOnes) {
    const CurvilinearFrame f(test::straight_line(100.0, 0.5, 0.0));
    for (double s : {-1.0, 0.0, 12.3, 50.0, 99.99, 100.0, 100.5}) {
        const Station st = f.station(s);
        for (double d : {-25.0, -3.0, 0.0, 1.5, 19.0, 21.0}) {
            Vec2 a{}, b{};
            ReferenceSample r;
            const FrameStatus want = f.evaluate(s, d, a, r);
            const FrameStatus got = st.status == FrameStatus::ok ? f.place(st, d, b) : st.status;
            ASSERT_EQ(got, want) << s << " " << d;
            if (want == FrameStatus::ok) {
                EXPECT_EQ(a.x, b.x);  // bit for bit
                EXPECT_EQ(a.y, b.y);
                EXPECT_EQ(r.theta, st.ref.theta);
            }
        }
    }
    EXPECT_EQ(f.station(NAN).status, FrameStatus::not_finite);
    Vec2 p{};
    EXPECT_EQ(f.place(f.station(50.0), NAN, p), FrameStatus::not_finite);
    EXPECT_EQ(f.place(f.station(50.0), INFINITY, p), FrameStatus::not_finite);
}

TEST(Frame, InnerSideBeyondRadiusIsNeverOk) {
    const double r = 15.0;
    const CurvilinearFrame f(test::circle_arc(r, 2.5, 0.25));
    // Points near the centre of the circle (q -> 0 or negative) project onto many places.
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> radius(0.0, 0.9 * r * 0.1);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int i = 0; i < 2000; ++i) {
        const double rho = radius(rng), phi = angle(rng);
        const Vec2 p{rho * std::cos(phi), rho * std::sin(phi)};  // q = rho / r < 0.09 < min_q
        const FrenetPoint fp = f.to_frenet(p);
        EXPECT_NE(fp.status, FrameStatus::ok) << p.x << "," << p.y;
    }
    // A U-turn road: a point between the two legs would project onto both: ambiguous.
    std::vector<Vec2> hairpin;
    for (int i = 0; i <= 100; ++i)
        hairpin.push_back({i * 0.5, 0.0});
    for (int i = 1; i < 63; ++i) {
        const double phi = -1.5707963 + i * 0.05;
        hairpin.push_back({50.0 + 4.0 * std::cos(phi), 4.0 + 4.0 * std::sin(phi)});
    }
    for (int i = 0; i <= 100; ++i)
        hairpin.push_back({50.0 - i * 0.5, 8.0});
    const CurvilinearFrame u_turn(hairpin, FrameConfig{20.0, 0.1});
    // Between the legs (8 m apart) the domain ends at the medial axis, 4 m from each leg.
    EXPECT_NEAR(u_turn.lateral_extent(25.0, true), 4.0, 0.1);
    EXPECT_NEAR(u_turn.lateral_extent(25.0, false), 20.0, 1e-9);
    const FrenetPoint lower = u_turn.to_frenet({25.0, 3.5});
    EXPECT_EQ(lower.status, FrameStatus::ok);
    EXPECT_NEAR(lower.s, 25.0, 1e-9);
    EXPECT_NEAR(lower.d, 3.5, 1e-9);
    const FrenetPoint upper = u_turn.to_frenet({25.0, 4.5});  // nearer to the upper leg
    EXPECT_EQ(upper.status, FrameStatus::ok);
    EXPECT_NEAR(upper.d, 3.5, 1e-6);
    EXPECT_GT(upper.s, 80.0);
    // Offsets beyond the medial axis are refused: they would come back on the other leg.
    Vec2 p{};
    EXPECT_EQ(u_turn.to_cartesian(25.0, 5.0, p), FrameStatus::ambiguous);
    EXPECT_EQ(u_turn.to_cartesian(25.0, 3.9, p), FrameStatus::ok);
    EXPECT_EQ(u_turn.to_frenet({25.0, -15.0}).status, FrameStatus::ok);
    // Every accepted (s, d) comes back to itself, right up to the medial axis.
    EXPECT_LT(worst_round_trip(u_turn, 19.9, 20000, 6), 1e-6);
}

TEST(Frame, BatchMatchesScalar) {
    const CurvilinearFrame f(test::clothoid(1.0 / 5000.0, 100.0, 0.5));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> us(-5.0, f.length() + 5.0);
    std::uniform_real_distribution<double> ud(-25.0, 25.0);
    const std::size_t n = 1000;
    std::vector<double> s(n), d(n), x(n), y(n), s2(n), d2(n);
    std::vector<FrameStatus> st(n), st2(n);
    for (std::size_t i = 0; i < n; ++i) {
        s[i] = us(rng);
        d[i] = ud(rng);
    }
    f.to_cartesian(s, d, x, y, st);
    f.to_frenet(x, y, s2, d2, st2);
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 p{};
        ASSERT_EQ(f.to_cartesian(s[i], d[i], p), st[i]);
        if (st[i] != FrameStatus::ok)
            continue;
        EXPECT_EQ(p.x, x[i]);
        const FrenetPoint fp = f.to_frenet(p);
        EXPECT_EQ(fp.status, st2[i]);
        EXPECT_EQ(fp.s, s2[i]);
    }
}

TEST(Frame, RejectsDegenerateInput) {
    EXPECT_THROW(CurvilinearFrame(std::vector<Vec2>{{0, 0}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(CurvilinearFrame(std::vector<Vec2>{{0, 0}, {1, 0}, {1, 0}, {2, 0}}),
                 std::invalid_argument);
    EXPECT_THROW(CurvilinearFrame(std::vector<Vec2>{{0, 0}, {1, 0}, {NAN, 0}}),
                 std::invalid_argument);
    EXPECT_THROW(CurvilinearFrame(std::vector<Vec2>{{0, 0}, {1, 0}, {0, 0.1}}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace frenetix::curvilinear
