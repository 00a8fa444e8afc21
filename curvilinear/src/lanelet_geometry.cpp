#include <algorithm>
#include <cmath>
#include <variant>

#include <frenetix/common/polygon.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>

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

namespace {
/// Unit direction of the polyline segment nearest to p.
Vec2 nearest_direction(const std::vector<Vec2>& line, Vec2 p) {
    double best = 1e300;
    Vec2 dir{1.0, 0.0};
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], b = line[i + 1];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double len2 = dx * dx + dy * dy;
        if (len2 <= 0.0)
            continue;
        const double u = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
        const double ex = a.x + u * dx - p.x, ey = a.y + u * dy - p.y;
        const double d2 = ex * ex + ey * ey;
        if (d2 < best) {
            best = d2;
            const double len = std::sqrt(len2);
            dir = {dx / len, dy / len};
        }
    }
    return dir;
}
}  // namespace

double lanelet_heading_at(const scenario::Lanelet& l, Vec2 p) {
    const Vec2 left = nearest_direction(l.left.points, p);
    const Vec2 right = nearest_direction(l.right.points, p);
    return std::atan2(left.y + right.y, left.x + right.x);
}

}  // namespace frenetix::curvilinear
