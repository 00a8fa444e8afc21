#include <algorithm>
#include <cmath>

#include <frenetix/common/polygon.hpp>

namespace frenetix {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + t * ab);
}

bool point_in_polygon(Vec2 p, std::span<const Vec2> ring, double tolerance) {
    const std::size_t n = ring.size();
    if (n < 3) {
        return false;
    }
    // An edge whose bounding box, grown by the tolerance and a margin far above the rounding of
    // the distance (about 1e-10 m at 1e5 m coordinates), misses p is neither within the
    // tolerance of p nor crossed by its ray unless it lies wholly to p's right: most edges of a
    // lanelet outline are skipped without the distance (the road check's hot path).
    const double grow = tolerance + 1e-6;
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = ring[i];
        const Vec2 b = ring[j];
        if (p.y < std::min(a.y, b.y) - grow || p.y > std::max(a.y, b.y) + grow ||
            p.x > std::max(a.x, b.x) + grow) {
            continue;  // neither near nor straddling the ray's height left of p
        }
        if (p.x >= std::min(a.x, b.x) - grow && distance_to_segment(p, a, b) <= tolerance) {
            return true;  // on the boundary
        }
        // Crossing number: count edges that straddle the horizontal ray to +x.
        if ((a.y > p.y) != (b.y > p.y)) {
            const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < x_cross) {
                inside = !inside;
            }
        }
    }
    return inside;
}

namespace {
double orient(Vec2 a, Vec2 b, Vec2 c) {
    return cross(b - a, c - a);
}
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}
}  // namespace

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double o1 = orient(a, b, c);
    const double o2 = orient(a, b, d);
    const double o3 = orient(c, d, a);
    const double o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
        return true;
    }
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

bool polygons_intersect(std::span<const Vec2> a, std::span<const Vec2> b) {
    if (a.size() < 3 || b.size() < 3) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Vec2 a0 = a[i];
        const Vec2 a1 = a[(i + 1) % a.size()];
        for (std::size_t j = 0; j < b.size(); ++j) {
            if (segments_intersect(a0, a1, b[j], b[(j + 1) % b.size()])) {
                return true;
            }
        }
    }
    return point_in_polygon(a[0], b) || point_in_polygon(b[0], a);
}

bool circle_intersects_polygon(Vec2 center, double radius, std::span<const Vec2> ring) {
    if (point_in_polygon(center, ring)) {
        return true;
    }
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (distance_to_segment(center, ring[i], ring[(i + 1) % ring.size()]) <= radius) {
            return true;
        }
    }
    return false;
}

std::array<Vec2, 4> rectangle_corners(Vec2 center, double length, double width,
                                      double orientation) {
    const Vec2 u{std::cos(orientation), std::sin(orientation)};
    const Vec2 v{-u.y, u.x};
    const Vec2 hl = 0.5 * length * u;
    const Vec2 hw = 0.5 * width * v;
    return {center - hl - hw, center + hl - hw, center + hl + hw, center - hl + hw};
}

}  // namespace frenetix
