#pragma once

#include <array>
#include <span>

#include <frenetix/common/vec2.hpp>

namespace frenetix {

/// Point-in-polygon for a simple polygon given as an open ring (any orientation). Points on the
/// boundary (within `tolerance` metres) count as inside, as in the CommonRoad checker.
[[nodiscard]] bool point_in_polygon(Vec2 p, std::span<const Vec2> ring, double tolerance = 1e-9);

/// Distance from p to the segment [a, b].
[[nodiscard]] double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

/// Whether the closed segments [a, b] and [c, d] share a point (touching counts).
[[nodiscard]] bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Whether two simple polygons (open rings) overlap or touch: an edge crossing, or one containing
/// the other.
[[nodiscard]] bool polygons_intersect(std::span<const Vec2> a, std::span<const Vec2> b);

/// Whether a disc overlaps or touches a simple polygon.
[[nodiscard]] bool circle_intersects_polygon(Vec2 center, double radius,
                                             std::span<const Vec2> ring);

/// Corners of a rectangle (length along its heading), counter-clockwise starting rear-right.
[[nodiscard]] std::array<Vec2, 4> rectangle_corners(Vec2 center, double length, double width,
                                                    double orientation);

}  // namespace frenetix
