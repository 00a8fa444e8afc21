// The public checker's curvilinear projection (costs/clcs_frame.hpp) against hand-derived values
// and the defining property of its pseudo-normals on random points.
#include "clcs_frame.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace frenetix::costs {
namespace {

using curvilinear::FrameStatus;

TEST(ClcsFrame, StraightReferenceGivesArcLengthFromTheExtendedStartAndSignedOffset) {
    const ClcsFrame f({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
    // Three 0.01 m points are added before the start, so s starts 0.03 m before (0, 0).
    const auto a = f.to_frenet({1.5, 0.7});
    ASSERT_EQ(a.status, FrameStatus::ok);
    EXPECT_NEAR(a.s, 1.53, 1e-12);
    EXPECT_NEAR(a.d, 0.7, 1e-12);
    const auto b = f.to_frenet({2.2, -0.4});
    ASSERT_EQ(b.status, FrameStatus::ok);
    EXPECT_NEAR(b.s, 2.23, 1e-12);
    EXPECT_NEAR(b.d, -0.4, 1e-12);
    EXPECT_NEAR(f.tangent_angle(1.0), 0.0, 1e-15);
    EXPECT_NEAR(f.length(), 3.05, 1e-12);
}

TEST(ClcsFrame, BentSegmentInterpolatesTheVertexSlopes) {
    // Segment (0,0)-(1,0): tangent at (0,0) from the extension point (-0.01,0) to (1,0), slope
    // 0; at (1,0) the chord (0,0)-(2,1), slope 1/2. For (0.5, 0.4):
    // lambda = (x + y m1) / (L - y (m2 - m1)) = 0.5 / (1 - 0.4 * 0.5) = 0.625, foot (0.625, 0),
    // d = |(0.5, 0.4) - (0.625, 0)| = sqrt(0.175625), s = 0.03 + 0.625.
    const ClcsFrame f({{0, 0}, {1, 0}, {2, 1}});
    const auto p = f.to_frenet({0.5, 0.4});
    ASSERT_EQ(p.status, FrameStatus::ok);
    EXPECT_NEAR(p.s, 0.655, 1e-12);
    EXPECT_NEAR(p.d, std::sqrt(0.175625), 1e-12);
    // Tangent: normalise(0.625 (2,1)/sqrt5 + 0.375 (1,0)).
    const double tx = 0.625 * 2.0 / std::sqrt(5.0) + 0.375, ty = 0.625 / std::sqrt(5.0);
    EXPECT_NEAR(f.tangent_angle(0.655), std::atan2(ty, tx), 1e-12);
    // Right of the chord: negative d.
    EXPECT_LT(f.to_frenet({0.5, -0.3}).d, 0.0);
}

TEST(ClcsFrame, EveryProjectionLiesOnItsSegmentsInterpolatedNormal) {
    // An arc of radius 30 m sampled every 2 m; random points within 5 m of it.
    std::vector<Vec2> ref;
    for (int i = 0; i <= 30; ++i) {
        const double a = i * 2.0 / 30.0;
        ref.push_back({30.0 * std::sin(a), 30.0 - 30.0 * std::cos(a)});
    }
    const ClcsFrame f(ref);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> along(0.1, 1.9), off(-5.0, 5.0);
    int checked = 0;
    for (int k = 0; k < 500; ++k) {
        const double a = along(rng), r = 30.0 - off(rng);
        const Vec2 p{r * std::sin(a), 30.0 - r * std::cos(a)};
        const auto fp = f.to_frenet(p);
        ASSERT_EQ(fp.status, FrameStatus::ok) << k;
        // Rebuild p from (s, d): the point at d along the normal of the tangent the checker
        // interpolates at s, from the chord point at s. Its tangent there is what tangent_angle
        // reports; the normal is perpendicular to it.
        const double th = f.tangent_angle(fp.s);
        const Vec2 n{-std::sin(th), std::cos(th)};
        // The chord point at s: walk the extended reference (three 0.01 m points before).
        const Vec2 t0 = (1.0 / norm(ref[0] - ref[1])) * (ref[0] - ref[1]);
        std::vector<Vec2> ext{ref[0] + 0.03 * t0, ref[0] + 0.02 * t0, ref[0] + 0.01 * t0};
        ext.insert(ext.end(), ref.begin(), ref.end());
        double s = 0.0;
        Vec2 foot = ext[0];
        for (std::size_t i = 0; i + 1 < ext.size(); ++i) {
            const double len = norm(ext[i + 1] - ext[i]);
            if (fp.s <= s + len) {
                const double u = (fp.s - s) / len;
                foot = ext[i] + u * (ext[i + 1] - ext[i]);
                break;
            }
            s += len;
        }
        // The normal from the chord point is interpolated by slopes, the reported tangent by
        // unit vectors: they agree to first order, so the rebuilt point is close, not equal.
        const Vec2 rebuilt = foot + fp.d * n;
        EXPECT_LT(norm(rebuilt - p), 2e-3) << k;
        // d is exactly the distance to the chord point, signed by the side.
        EXPECT_NEAR(std::abs(fp.d), norm(p - foot), 1e-9) << k;
        ++checked;
    }
    EXPECT_EQ(checked, 500);
}

TEST(ClcsFrame, ProjectionDomainIsABandAsWideAsTheTightestTurnAllows) {
    // Straight: no two vertex normals cross, so the band is the default 20 m on both sides.
    const ClcsFrame straight({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
    EXPECT_EQ(straight.to_frenet({1.5, 19.9}).status, FrameStatus::ok);
    EXPECT_EQ(straight.to_frenet({1.5, -19.9}).status, FrameStatus::ok);
    EXPECT_NE(straight.to_frenet({1.5, 20.1}).status, FrameStatus::ok);
    EXPECT_NE(straight.to_frenet({1.5, -20.1}).status, FrameStatus::ok);
    // The domain ends at the second extension point past each end (0.01 m beyond the end).
    EXPECT_NE(straight.to_frenet({3.05, 0.0}).status, FrameStatus::ok);
    EXPECT_NE(straight.to_frenet({-0.025, 0.0}).status, FrameStatus::ok);
    // A left turn of radius 8 m (vertices on the circle every 0.1 rad): consecutive normals
    // cross at the centre, 8 m to the left, so the band is 8 - 0.1 m on the left everywhere,
    // even far from the turn, and 20 m on the right.
    std::vector<Vec2> ref;
    for (int i = -20; i <= 0; ++i)
        ref.push_back({0.5 * i, 0.0});  // 10 m straight
    for (int i = 1; i <= 10; ++i) {
        const double a = 0.1 * i;
        ref.push_back({8.0 * std::sin(a), 8.0 - 8.0 * std::cos(a)});
    }
    const ClcsFrame turn(ref);
    EXPECT_EQ(turn.to_frenet({-8.0, 7.8}).status, FrameStatus::ok);
    EXPECT_NE(turn.to_frenet({-8.0, 8.0}).status, FrameStatus::ok);
    EXPECT_EQ(turn.to_frenet({-8.0, -19.8}).status, FrameStatus::ok);
    EXPECT_NE(turn.to_frenet({-8.0, -20.2}).status, FrameStatus::ok);
}

TEST(ClcsFrame, RejectsDegenerateReferences) {
    EXPECT_THROW(ClcsFrame({{0, 0}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(ClcsFrame({{0, 0}, {1, 0}, {1, 0}, {2, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace frenetix::costs
