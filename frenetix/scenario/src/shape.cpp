#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <frenetix/common/polygon.hpp>
#include <frenetix/scenario/shape.hpp>

namespace frenetix::scenario {

namespace {
Vec2 rotated(Vec2 p, double c, double s) {
    return {c * p.x + s * p.y, -s * p.x + c * p.y};  // turned by -angle
}
void grow(Aabb& b, Vec2 p) {
    b.min_x = std::min(b.min_x, p.x), b.max_x = std::max(b.max_x, p.x);
    b.min_y = std::min(b.min_y, p.y), b.max_y = std::max(b.max_y, p.y);
}
}  // namespace

Aabb bounds_in_frame(const Shape& shape, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Aabb b{1e300, 1e300, -1e300, -1e300};
    if (const auto* r = std::get_if<Rectangle>(&shape)) {
        for (const Vec2 p : rectangle_corners(r->center, r->length, r->width, r->orientation))
            grow(b, rotated(p, c, s));
    } else if (const auto* ci = std::get_if<Circle>(&shape)) {
        const Vec2 m = rotated(ci->center, c, s);
        b = {m.x - ci->radius, m.y - ci->radius, m.x + ci->radius, m.y + ci->radius};
    } else {
        for (const Vec2 p : std::get<Polygon>(shape).vertices)
            grow(b, rotated(p, c, s));
    }
    return b;
}

Aabb bounds_in_frame(const ShapeGroup& g, double angle) {
    if (g.empty())
        throw std::invalid_argument("bounds_in_frame: an empty shape group");
    Aabb b = bounds_in_frame(g.front(), angle);
    for (const auto& shape : g) {
        const Aabb o = bounds_in_frame(shape, angle);
        b.min_x = std::min(b.min_x, o.min_x), b.max_x = std::max(b.max_x, o.max_x);
        b.min_y = std::min(b.min_y, o.min_y), b.max_y = std::max(b.max_y, o.max_y);
    }
    return b;
}

Vec2 region_center(const ShapeGroup& g) {
    const Aabb b = bounds_in_frame(g, 0.0);
    return {0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)};
}

}  // namespace frenetix::scenario
