#pragma once

#include <cmath>

namespace frenetix {

/// A point or vector in the plane, in metres. A plain aggregate so that arrays of it stay trivially
/// copyable and can be handed to the SoA converters without repacking.
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    constexpr Vec2& operator+=(Vec2 o) {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o) {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
    friend constexpr Vec2 operator*(Vec2 a, double k) { return {k * a.x, k * a.y}; }
    friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

[[nodiscard]] constexpr double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.y * b.y;
}
/// z-component of the 3-D cross product: positive when b lies counter-clockwise of a.
[[nodiscard]] constexpr double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}
[[nodiscard]] inline double norm(Vec2 a) {
    return std::hypot(a.x, a.y);
}
[[nodiscard]] inline double distance(Vec2 a, Vec2 b) {
    return norm(a - b);
}
[[nodiscard]] constexpr Vec2 midpoint(Vec2 a, Vec2 b) {
    return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
}
/// The point `distance` ahead of p along `heading` (behind it for a negative distance): the
/// rear-axle <-> box-centre shift of the vehicle model and of every box placed along a path.
[[nodiscard]] inline Vec2 ahead_of(Vec2 p, double heading, double distance) {
    return {p.x + distance * std::cos(heading), p.y + distance * std::sin(heading)};
}
[[nodiscard]] inline bool is_finite(Vec2 a) {
    return std::isfinite(a.x) && std::isfinite(a.y);
}

}  // namespace frenetix
