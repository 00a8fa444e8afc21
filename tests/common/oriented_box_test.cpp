// The fast 2-D collision predicates against FCL (the reference) on random pairs, and hand cases.
#include <algorithm>
#include <cmath>
#include <random>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>

namespace frenetix {
namespace {

fcl::Transform3d pose(double x, double y, double theta) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = fcl::Vector3d(x, y, 0.0);
    tf.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return tf;
}

bool fcl_collide(const std::shared_ptr<fcl::CollisionGeometryd>& a, const fcl::Transform3d& ta,
                 const std::shared_ptr<fcl::CollisionGeometryd>& b, const fcl::Transform3d& tb) {
    fcl::CollisionObjectd oa(a, ta), ob(b, tb);
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(&oa, &ob, req, res);
    return res.isCollision();
}

/// A convex polygon as a 1 m-thick prism (counter-clockwise ring), for FCL.
std::shared_ptr<fcl::CollisionGeometryd> prism(const std::vector<Vec2>& ccw) {
    const int k = static_cast<int>(ccw.size());
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    for (const Vec2 p : ccw)
        vertices->emplace_back(p.x, p.y, 0.5);
    for (const Vec2 p : ccw)
        vertices->emplace_back(p.x, p.y, -0.5);
    auto faces = std::make_shared<std::vector<int>>();
    faces->push_back(k);  // top, counter-clockwise seen from +z
    for (int i = 0; i < k; ++i)
        faces->push_back(i);
    faces->push_back(k);  // bottom, reversed
    for (int i = k - 1; i >= 0; --i)
        faces->push_back(k + i);
    for (int i = 0; i < k; ++i) {  // sides
        const int j = (i + 1) % k;
        faces->insert(faces->end(), {4, i, k + i, k + j, j});
    }
    return std::make_shared<fcl::Convexd>(vertices, 2 + k, faces);
}

/// Convex hull (counter-clockwise) of random points: Andrew's monotone chain.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(),
              [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<Vec2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0)
            --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 0)
            --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

/// Largest gap over the separating axes of two convex rings: > 0 separated, < 0 overlapping,
/// ~0 touching (the cases a floating-point comparison cannot decide).
double sat_gap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    double gap = -std::numeric_limits<double>::infinity();
    for (const auto* ring : {&a, &b}) {
        for (std::size_t i = 0; i < ring->size(); ++i) {
            const Vec2 e = (*ring)[(i + 1) % ring->size()] - (*ring)[i];
            const Vec2 n = (1.0 / norm(e)) * Vec2{-e.y, e.x};
            double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
            for (const Vec2 p : a)
                a0 = std::min(a0, dot(p, n)), a1 = std::max(a1, dot(p, n));
            for (const Vec2 p : b)
                b0 = std::min(b0, dot(p, n)), b1 = std::max(b1, dot(p, n));
            gap = std::max(gap, std::max(b0 - a1, a0 - b1));
        }
    }
    return gap;
}

std::vector<Vec2> ring_of(const OrientedBox& b) {
    return {b.corners().begin(), b.corners().end()};
}

TEST(OrientedBox, HandCases) {
    const OrientedBox a({0, 0}, 0.0, 4.0, 2.0);
    EXPECT_TRUE(a.overlaps(OrientedBox({3.9, 0}, 0.0, 4.0, 2.0)));
    EXPECT_TRUE(a.overlaps(OrientedBox({4.0, 0}, 0.0, 4.0, 2.0)));  // touching edges collide
    EXPECT_FALSE(a.overlaps(OrientedBox({4.01, 0}, 0.0, 4.0, 2.0)));
    // Rotated 45 degrees: AABBs overlap but the boxes do not.
    // Rotated -45 degrees at (2.6, 1.6): the AABBs overlap near a's corner (2, 1), but the edge
    // x + y = 3.846 of r separates the boxes.
    const OrientedBox r({2.6, 1.6}, -0.7853981633974483, 2.0, 0.5);
    EXPECT_TRUE(a.aabb().overlaps(r.aabb()));
    EXPECT_FALSE(a.overlaps(r));
    EXPECT_TRUE(a.overlaps_circle({3.0, 0.0}, 1.0));
    EXPECT_FALSE(a.overlaps_circle({3.0, 2.0}, 1.0));  // nearest corner (2, 1): 1.41 away
    EXPECT_TRUE(a.contains({2.0, 1.0}));
    const std::vector<Vec2> tri{{1.5, 0.5}, {5, 0.5}, {5, 3}};
    EXPECT_TRUE(a.overlaps_convex(tri));
    EXPECT_TRUE(a.overlaps_polygon(tri));
    EXPECT_TRUE(is_convex(tri));
    EXPECT_FALSE(is_convex(std::vector<Vec2>{{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}));
}

TEST(OrientedBox, BoxPairsAgreeWithFcl) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> pos(-4.0, 4.0), size(0.3, 5.0), ang(-3.2, 3.2);
    int collisions = 0, compared = 0;
    for (int i = 0; i < 10000; ++i) {
        const double la = size(rng), wa = size(rng), lb = size(rng), wb = size(rng);
        const double xa = pos(rng), ya = pos(rng), ta = ang(rng);
        const double xb = pos(rng), yb = pos(rng), tb = ang(rng);
        const OrientedBox a({xa, ya}, ta, la, wa), b({xb, yb}, tb, lb, wb);
        if (std::abs(sat_gap(ring_of(a), ring_of(b))) < 1e-9)
            continue;  // touching: undecidable
        const bool ours = a.overlaps(b);
        const bool theirs = fcl_collide(std::make_shared<fcl::Boxd>(la, wa, 1.0), pose(xa, ya, ta),
                                        std::make_shared<fcl::Boxd>(lb, wb, 1.0), pose(xb, yb, tb));
        ASSERT_EQ(ours, theirs) << i;
        collisions += ours;
        ++compared;
    }
    EXPECT_GT(compared, 9900);
    EXPECT_GT(collisions, 2000);  // both outcomes well represented
    EXPECT_LT(collisions, 8000);
}

TEST(OrientedBox, BoxPolygonAndPolygonPairsAgreeWithFcl) {
    std::mt19937 rng(32);
    std::uniform_real_distribution<double> pos(-3.0, 3.0), spread(-2.0, 2.0), size(0.3, 4.0),
        ang(-3.2, 3.2);
    std::uniform_int_distribution<int> count(3, 8);
    int collisions = 0, compared = 0;
    auto random_polygon = [&] {
        std::vector<Vec2> pts;
        const Vec2 c{pos(rng), pos(rng)};
        for (int k = count(rng); k > 0; --k)
            pts.push_back(c + Vec2{spread(rng), spread(rng)});
        return convex_hull(pts);
    };
    for (int i = 0; i < 10000; ++i) {
        const auto poly = random_polygon();
        if (poly.size() < 3 || std::abs(signed_area(poly)) < 1e-3)
            continue;
        const double l = size(rng), w = size(rng), x = pos(rng), y = pos(rng), t = ang(rng);
        const OrientedBox box({x, y}, t, l, w);
        // GJK in FCL (libccd) decides near-contact cases only to its own tolerance.
        if (std::abs(sat_gap(ring_of(box), poly)) < 1e-6)
            continue;
        const bool theirs = fcl_collide(std::make_shared<fcl::Boxd>(l, w, 1.0), pose(x, y, t),
                                        prism(poly), fcl::Transform3d::Identity());
        ASSERT_EQ(box.overlaps_convex(poly), theirs) << i;
        ASSERT_EQ(box.overlaps_polygon(poly), theirs) << i;
        // Polygon against polygon (the general predicate), same oracle.
        const auto other = random_polygon();
        if (other.size() >= 3 && std::abs(signed_area(other)) > 1e-3 &&
            std::abs(sat_gap(poly, other)) > 1e-6) {
            ASSERT_EQ(polygons_intersect(poly, other),
                      fcl_collide(prism(poly), fcl::Transform3d::Identity(), prism(other),
                                  fcl::Transform3d::Identity()))
                << i;
        }
        collisions += theirs;
        ++compared;
    }
    EXPECT_GT(compared, 9000);
    EXPECT_GT(collisions, 1500);
    EXPECT_LT(collisions, compared - 1500);
}

}  // namespace
}  // namespace frenetix
