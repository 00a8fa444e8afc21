#pragma once

#include <variant>
#include <vector>

#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/vec2.hpp>

namespace frenetix::scenario {

/// `<rectangle>`: length along its own x-axis, width across; centre and orientation default to 0,
/// which for an obstacle means "relative to the obstacle's state" (shape centred on the state
/// position and turned by the state orientation).
struct Rectangle {
    double length = 0.0;
    double width = 0.0;
    Vec2 center{};
    double orientation = 0.0;
    friend bool operator==(const Rectangle&, const Rectangle&) = default;
};

struct Circle {
    double radius = 0.0;
    Vec2 center{};
    friend bool operator==(const Circle&, const Circle&) = default;
};

/// `<polygon>` with at least three vertices, stored open (the first vertex is not repeated).
struct Polygon {
    std::vector<Vec2> vertices;
    friend bool operator==(const Polygon&, const Polygon&) = default;
};

using Shape = std::variant<Rectangle, Circle, Polygon>;

/// One `<shape>` element: one or more shapes that together form the occupied region.
using ShapeGroup = std::vector<Shape>;

/// The bounds of a shape (in its stored coordinates) seen in a frame turned by `angle`: the
/// axis-aligned box of its points after rotating them by -angle.
[[nodiscard]] Aabb bounds_in_frame(const Shape& s, double angle);
/// bounds_in_frame over every shape of a group (the group must not be empty).
[[nodiscard]] Aabb bounds_in_frame(const ShapeGroup& g, double angle);

/// The centre of a region's axis-aligned bounding box: the representative point of a position
/// given as a region.
[[nodiscard]] Vec2 region_center(const ShapeGroup& g);

}  // namespace frenetix::scenario
