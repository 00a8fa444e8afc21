#include <algorithm>
#include <cmath>
#include <variant>

#include <curvilinear/lanelet_geometry.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix::curvilinear {

std::vector<Vec2> lanelet_polygon(const scenario::Lanelet& l) {
    std::vector<Vec2> ring(l.right.points.begin(), l.right.points.end());
    ring.insert(ring.end(), l.left.points.rbegin(), l.left.points.rend());
    return ring;
}

bool shape_contains(const scenario::Shape& shape, Vec2 p) {
    if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
        // In the rectangle's own frame: |u| <= l/2 and |v| <= w/2 (boundary counts).
        const Vec2 rel = p - r->center;
        const double c = std::cos(r->orientation), s = std::sin(r->orientation);
        const double u = c * rel.x + s * rel.y;
        const double v = -s * rel.x + c * rel.y;
        constexpr double kTol = 1e-9;
        return std::abs(u) <= 0.5 * r->length + kTol && std::abs(v) <= 0.5 * r->width + kTol;
    }
    if (const auto* c = std::get_if<scenario::Circle>(&shape)) {
        return distance(p, c->center) <= c->radius + 1e-9;
    }
    return point_in_polygon(p, std::get<scenario::Polygon>(shape).vertices);
}

bool shape_intersects_lanelet(const scenario::Shape& shape, const std::vector<Vec2>& ring) {
    if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
        const auto corners = rectangle_corners(r->center, r->length, r->width, r->orientation);
        return polygons_intersect(corners, ring);
    }
    if (const auto* c = std::get_if<scenario::Circle>(&shape)) {
        return circle_intersects_polygon(c->center, c->radius, ring);
    }
    return polygons_intersect(std::get<scenario::Polygon>(shape).vertices, ring);
}

std::vector<int> lanelets_containing(const scenario::Scenario& s, Vec2 p) {
    std::vector<int> ids;
    for (const auto& l : s.lanelets()) {
        if (point_in_polygon(p, lanelet_polygon(l))) {
            ids.push_back(l.id);
        }
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

}  // namespace frenetix::curvilinear
