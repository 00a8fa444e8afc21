// The driver's line through tight corners (curvilinear/line_optimiser).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/curvilinear/line_optimiser.hpp>
#include <frenetix/curvilinear/reference_path.hpp>

namespace frenetix::curvilinear {
namespace {

constexpr double kPi = std::numbers::pi;

/// A lane centre line: `before` m straight east, a left turn of `angle` rad at radius r, `after`
/// m straight, sampled every h m (arc length).
std::vector<Vec2> corner(double r, double angle, double before, double after, double h) {
    std::vector<Vec2> p;
    const double total = before + r * angle + after;
    const int n = static_cast<int>(std::round(total / h));
    const Vec2 arc_end{before + r * std::sin(angle), r * (1.0 - std::cos(angle))};
    for (int i = 0; i <= n; ++i) {
        const double s = total * i / n;
        if (s <= before) {
            p.push_back({s, 0.0});
        } else if (s <= before + r * angle) {
            const double phi = (s - before) / r;
            p.push_back({before + r * std::sin(phi), r * (1.0 - std::cos(phi))});
        } else {
            const double u = s - before - r * angle;
            p.push_back(arc_end + u * Vec2{std::cos(angle), std::sin(angle)});
        }
    }
    return p;
}

struct LineShape {
    double max_kappa = 0.0, max_rate = 0.0;  ///< |kappa| (1/m), |dkappa/ds| (1/m^2)
};

LineShape shape_of(const std::vector<Vec2>& p) {
    LineShape out;
    double previous = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const double k = menger_curvature(p[i - 1], p[i], p[i + 1]);
        out.max_kappa = std::max(out.max_kappa, std::abs(k));
        if (i >= 2)
            out.max_rate =
                std::max(out.max_rate, std::abs(k - previous) / distance(p[i], p[i - 1]));
        previous = k;
    }
    return out;
}

/// Signed offsets of q's vertices from p's along p's left normals (same vertex count).
std::vector<double> offsets(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    const auto n = left_normals(p);
    std::vector<double> e;
    for (std::size_t i = 0; i < p.size(); ++i)
        e.push_back(dot(q[i] - p[i], n[i]));
    return e;
}

TEST(MengerCurvature, CircleThroughThreePoints) {
    // Three points on a circle of radius 7, counter-clockwise: +1/7; clockwise: -1/7.
    const double r = 7.0;
    auto on = [&](double phi) { return Vec2{r * std::cos(phi), r * std::sin(phi)}; };
    EXPECT_NEAR(menger_curvature(on(0.0), on(0.3), on(0.9)), 1.0 / r, 1e-12);
    EXPECT_NEAR(menger_curvature(on(0.9), on(0.3), on(0.0)), -1.0 / r, 1e-12);
    // Hand-derived: (0,0), (1,0), (1,1): a right angle, circumradius sqrt(2)/2.
    EXPECT_NEAR(menger_curvature({0, 0}, {1, 0}, {1, 1}), std::sqrt(2.0), 1e-12);
    EXPECT_EQ(menger_curvature({0, 0}, {1, 0}, {2, 0}), 0.0);
    EXPECT_EQ(menger_curvature({0, 0}, {0, 0}, {2, 1}), 0.0);
}

TEST(LeftNormals, PointLeftOfTheDirection) {
    const std::vector<Vec2> p{{0, 0}, {1, 0}, {2, 0}};
    for (const Vec2 n : left_normals(p)) {
        EXPECT_NEAR(n.x, 0.0, 1e-15);
        EXPECT_NEAR(n.y, 1.0, 1e-15);
    }
}

TEST(LineOptimiser, StraightLaneStaysAtTheCentre) {
    const auto p = corner(7.0, 0.0, 60.0, 0.0, 0.5);
    const std::vector<double> room(p.size(), 1.75);
    LineOptimiserReport report;
    const auto q = optimise_line(p, 0.5, room, room, LineOptimiserConfig{}, &report);
    EXPECT_FALSE(report.optimised);
    EXPECT_EQ(q, p);
}

TEST(LineOptimiser, SevenMetreCornerAtSixMetresPerSecond) {
    // A 90 degree left turn of radius 7 m in a 3.5 m lane. Following a line at v takes a
    // steering rate of about wheelbase x |dkappa/ds| x v (delta = atan(l kappa)); the KS vehicle
    // (wheelbase 2.578 m, type 1) has 0.4 rad/s.
    // The lane centre line smoothed as build_reference_path smooths it (its straight
    // extensions included).
    const double h = 0.5, wheelbase = 2.578, v = 6.0;
    const ReferencePathConfig path_config;
    const auto p = smooth_path(corner(7.0, 0.5 * kPi, 40.0, 40.0, 0.25), path_config);
    const std::vector<double> room(p.size(), 1.75);
    LineOptimiserConfig c;
    LineOptimiserReport report;
    const auto q = optimise_line(p, h, room, room, c, &report);
    ASSERT_TRUE(report.optimised);
    EXPECT_GT(report.free_vertices, 100u);
    EXPECT_LT(report.cost_after, report.cost_before);
    const LineShape before = shape_of(p), after = shape_of(q);
    // The centre line (its curvature reaching 1/7 over one control spacing) needs more
    // steering rate at 6 m/s than the vehicle has.
    EXPECT_NEAR(before.max_kappa, 1.0 / 7.0, 0.01);
    EXPECT_GT(wheelbase * before.max_rate * v, 0.4)
        << "max dkappa/ds " << before.max_rate << " 1/m^2";
    // The optimised line: lower peak curvature, and a curvature rate 6 m/s can follow.
    EXPECT_LT(after.max_kappa, 0.9 / 7.0);
    EXPECT_LT(wheelbase * after.max_rate * v, 0.4)
        << "max dkappa/ds " << after.max_rate << " 1/m^2, kappa " << after.max_kappa;
    // Within the lane, the clearance kept from both edges.
    const auto e = offsets(p, q);
    for (double x : e) {
        ASSERT_LE(x, 1.75 - c.edge_clearance_m + 1e-6);
        ASSERT_GE(x, -(1.75 - c.edge_clearance_m) - 1e-6);
    }
    // It cuts the corner: inside (left) at the apex, the point nearest the arc's middle.
    const Vec2 middle{40.0 + 7.0 * std::sin(kPi / 4), 7.0 * (1.0 - std::cos(kPi / 4))};
    std::size_t apex = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (distance(p[i], middle) < distance(p[apex], middle))
            apex = i;
    }
    EXPECT_GT(e[apex], 0.2);
}

TEST(LineOptimiser, NoRoomKeepsTheCentreLine) {
    // Lanes no wider than the clearance: nothing may move, the solver does not run.
    const auto p = corner(7.0, 0.5 * kPi, 40.0, 40.0, 0.5);
    const std::vector<double> room(p.size(), 0.9);
    LineOptimiserReport report;
    const auto q = optimise_line(p, 0.5, room, room, LineOptimiserConfig{}, &report);
    EXPECT_FALSE(report.optimised);
    for (std::size_t i = 0; i < p.size(); ++i)
        ASSERT_EQ(q[i], p[i]) << i;
}

TEST(LineOptimiser, MirroredCornerGivesTheMirroredLine) {
    // Property: the problem mirrored about the x-axis (a right turn) gives the mirrored line.
    const double h = 0.5;
    const auto p = corner(9.0, 0.4 * kPi, 30.0, 30.0, h);
    std::vector<Vec2> m;
    for (const Vec2 v : p)
        m.push_back({v.x, -v.y});
    const std::vector<double> left(p.size(), 2.0), right(p.size(), 1.6);
    const auto q = optimise_line(p, h, left, right, LineOptimiserConfig{});
    const auto qm = optimise_line(m, h, right, left, LineOptimiserConfig{});
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_NEAR(qm[i].x, q[i].x, 1e-6) << i;
        ASSERT_NEAR(qm[i].y, -q[i].y, 1e-6) << i;
    }
}

}  // namespace
}  // namespace frenetix::curvilinear
