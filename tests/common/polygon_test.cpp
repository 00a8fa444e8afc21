// Polygon predicates against hand values, and point-in-polygon against a slow oracle (winding
// number) on random polygons.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix {
namespace {

TEST(Polygon, HandValues) {
    const std::vector<Vec2> square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    EXPECT_TRUE(point_in_polygon({2, 2}, square));
    EXPECT_TRUE(point_in_polygon({4, 2}, square));  // boundary counts
    EXPECT_TRUE(point_in_polygon({0, 0}, square));
    EXPECT_FALSE(point_in_polygon({4.001, 2}, square));
    EXPECT_DOUBLE_EQ(distance_to_segment({2, 3}, {0, 0}, {4, 0}), 3.0);
    EXPECT_DOUBLE_EQ(distance_to_segment({7, 4}, {0, 0}, {4, 0}), 5.0);
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
    EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));  // touching end points
    EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
    const std::vector<Vec2> inner{{1, 1}, {2, 1}, {2, 2}};
    EXPECT_TRUE(polygons_intersect(square, inner));  // containment, no edge crossing
    const std::vector<Vec2> far{{10, 10}, {11, 10}, {11, 11}};
    EXPECT_FALSE(polygons_intersect(square, far));
    EXPECT_TRUE(circle_intersects_polygon({6, 2}, 2.0, square));  // touches the edge x = 4
    EXPECT_FALSE(circle_intersects_polygon({6, 2}, 1.9, square));
    const auto c = rectangle_corners({1, 1}, 4.0, 2.0, 0.0);
    EXPECT_EQ(c[0], (Vec2{-1, 0}));
    EXPECT_EQ(c[2], (Vec2{3, 2}));
}

double winding_number(Vec2 p, const std::vector<Vec2>& ring) {
    double total = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i] - p;
        const Vec2 b = ring[(i + 1) % ring.size()] - p;
        total += std::atan2(cross(a, b), dot(a, b));
    }
    return total / kTwoPi;
}

TEST(Polygon, PointInPolygonMatchesWindingNumberOnRandomStarPolygons) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> radius(1.0, 5.0), coord(-6.0, 6.0);
    for (int poly = 0; poly < 200; ++poly) {
        // A star-shaped (hence simple) polygon with random radii, often non-convex.
        std::vector<Vec2> ring;
        const int n = 3 + poly % 12;
        for (int k = 0; k < n; ++k) {
            const double phi = kTwoPi * k / n;
            const double r = radius(rng);
            ring.push_back({r * std::cos(phi), r * std::sin(phi)});
        }
        for (int q = 0; q < 200; ++q) {
            const Vec2 p{coord(rng), coord(rng)};
            const double w = winding_number(p, ring);
            bool near_edge = false;
            for (std::size_t i = 0; i < ring.size(); ++i) {
                near_edge = near_edge ||
                            distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]) < 1e-6;
            }
            if (near_edge)
                continue;  // the oracle is unreliable on the boundary
            ASSERT_EQ(point_in_polygon(p, ring), std::abs(w) > 0.5)
                << poly << " " << p.x << "," << p.y;
        }
    }
}

/// The test without the bounding-box skip: every edge's distance and crossing.
bool point_in_polygon_reference(Vec2 p, const std::vector<Vec2>& ring, double tolerance) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[i], b = ring[j];
        if (distance_to_segment(p, a, b) <= tolerance)
            return true;
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
            inside = !inside;
    }
    return inside;
}

TEST(Polygon, PointInPolygonEqualsTheUnskippedTestOnAndNearTheBoundary) {
    // Far from the origin (as map coordinates are), with query points on vertices, on edges,
    // a hair beside them and at random; tolerance 0 is the road check's.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> radius(1.0, 40.0), unit(0.0, 1.0), coord(-50.0, 50.0);
    const Vec2 origin{43210.5, -8765.25};
    int on_boundary = 0;
    for (int poly = 0; poly < 300; ++poly) {
        std::vector<Vec2> ring;
        const int n = 3 + poly % 20;
        for (int k = 0; k < n; ++k) {
            const double phi = kTwoPi * k / n;
            const double r = radius(rng);
            ring.push_back(origin + Vec2{r * std::cos(phi), r * std::sin(phi)});
        }
        for (int q = 0; q < 300; ++q) {
            const std::size_t e = static_cast<std::size_t>(q) % ring.size();
            const Vec2 a = ring[e], b = ring[(e + 1) % ring.size()];
            Vec2 p{};
            switch (q % 4) {
                case 0:
                    p = a;
                    break;
                case 1:
                    p = a + unit(rng) * (b - a);
                    break;
                case 2:
                    p = a + unit(rng) * (b - a) + 1e-9 * Vec2{unit(rng) - 0.5, unit(rng) - 0.5};
                    break;
                default:
                    p = origin + Vec2{coord(rng), coord(rng)};
                    break;
            }
            for (const double tol : {0.0, 1e-9, 0.25}) {
                const bool expected = point_in_polygon_reference(p, ring, tol);
                on_boundary += expected && distance_to_segment(p, a, b) <= tol;
                ASSERT_EQ(point_in_polygon(p, ring, tol), expected)
                    << poly << " " << q << " tol " << tol;
            }
        }
    }
    EXPECT_GT(on_boundary, 10000);  // the boundary cases were exercised
}

}  // namespace
}  // namespace frenetix
