#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix {

OrientedBox::OrientedBox(Vec2 center, double orientation, double length, double width)
    : OrientedBox(along(center, {std::cos(orientation), std::sin(orientation)}, length, width)) {}

OrientedBox OrientedBox::along(Vec2 center, Vec2 heading, double length, double width) {
    OrientedBox b;
    b.center_ = center;
    b.u_ = heading;
    b.v_ = {-heading.y, heading.x};
    b.hl_ = 0.5 * length;
    b.hw_ = 0.5 * width;
    const Vec2 a = b.hl_ * b.u_;
    const Vec2 w = b.hw_ * b.v_;
    b.corners_ = {center - a - w, center + a - w, center + a + w, center - a + w};
    // Extents along x and y: |a.x| + |w.x|, |a.y| + |w.y|.
    const double ex = std::abs(a.x) + std::abs(w.x);
    const double ey = std::abs(a.y) + std::abs(w.y);
    b.aabb_ = {center.x - ex, center.y - ey, center.x + ex, center.y + ey};
    return b;
}

bool OrientedBox::overlaps(const OrientedBox& o) const {
    if (!aabb_.overlaps(o.aabb_))
        return false;
    const Vec2 d = o.center_ - center_;
    // Separating axis candidates: the two axes of each box. Radii of both boxes projected on
    // the axis; separated when the centre distance exceeds their sum (touching = overlap).
    auto separated = [&](Vec2 axis) {
        const double ra = hl_ * std::abs(dot(u_, axis)) + hw_ * std::abs(dot(v_, axis));
        const double rb = o.hl_ * std::abs(dot(o.u_, axis)) + o.hw_ * std::abs(dot(o.v_, axis));
        return std::abs(dot(d, axis)) > ra + rb;
    };
    return !(separated(u_) || separated(v_) || separated(o.u_) || separated(o.v_));
}

bool OrientedBox::overlaps_convex(std::span<const Vec2> poly) const {
    const std::size_t n = poly.size();
    if (n < 3)
        return false;
    auto project_box = [&](Vec2 axis, double& lo, double& hi) {
        const double c = dot(center_, axis);
        const double r = hl_ * std::abs(dot(u_, axis)) + hw_ * std::abs(dot(v_, axis));
        lo = c - r;
        hi = c + r;
    };
    auto project_poly = [&](Vec2 axis, double& lo, double& hi) {
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (const Vec2 p : poly) {
            const double s = dot(p, axis);
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
    };
    auto separated = [&](Vec2 axis) {
        double a0, a1, b0, b1;
        project_box(axis, a0, a1);
        project_poly(axis, b0, b1);
        return a1 < b0 || b1 < a0;
    };
    if (separated(u_) || separated(v_))
        return false;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e = poly[(i + 1) % n] - poly[i];
        if (e.x == 0.0 && e.y == 0.0)
            continue;
        if (separated(Vec2{-e.y, e.x}))
            return false;
    }
    return true;
}

bool OrientedBox::overlaps_polygon(std::span<const Vec2> poly) const {
    // The edge tests below answer "no contact" for NaN coordinates, and aabb_of skips NaN
    // vertices: contact cannot be ruled out, so it is reported.
    const auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
    if (!std::all_of(corners_.begin(), corners_.end(), finite) ||
        !std::all_of(poly.begin(), poly.end(), finite))
        return true;
    if (!aabb_.overlaps(aabb_of(poly)))
        return false;
    return polygons_intersect(corners_, poly);
}

bool OrientedBox::overlaps_circle(Vec2 c, double r) const {
    const Vec2 d = c - center_;
    // Closest point of the box to the circle centre, in the box frame.
    const double pu = std::clamp(dot(d, u_), -hl_, hl_);
    const double pv = std::clamp(dot(d, v_), -hw_, hw_);
    const Vec2 closest = center_ + pu * u_ + pv * v_;
    const Vec2 gap = c - closest;
    return !(dot(gap, gap) > r * r);  // NaN: contact
}

bool OrientedBox::contains(Vec2 p) const {
    const Vec2 d = p - center_;
    return std::abs(dot(d, u_)) <= hl_ && std::abs(dot(d, v_)) <= hw_;
}

Aabb aabb_of(std::span<const Vec2> points) {
    Aabb b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Vec2 p : points) {
        b.min_x = std::min(b.min_x, p.x);
        b.min_y = std::min(b.min_y, p.y);
        b.max_x = std::max(b.max_x, p.x);
        b.max_y = std::max(b.max_y, p.y);
    }
    return b;
}

bool is_convex(std::span<const Vec2> ring) {
    const std::size_t n = ring.size();
    if (n < 3)
        return false;
    int sign = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double c = cross(ring[(i + 1) % n] - ring[i], ring[(i + 2) % n] - ring[(i + 1) % n]);
        if (c == 0.0)
            continue;
        const int s = c > 0 ? 1 : -1;
        if (sign != 0 && s != sign)
            return false;
        sign = s;
    }
    return sign != 0;
}

}  // namespace frenetix
