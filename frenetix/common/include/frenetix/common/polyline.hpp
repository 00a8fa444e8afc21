#pragma once

#include <span>
#include <vector>

#include <frenetix/common/vec2.hpp>

namespace frenetix {

/// Total length of the polyline through the points, in metres (0 for fewer than two points).
[[nodiscard]] double polyline_length(std::span<const Vec2> points);

/// Point-wise mean of two polylines of equal size (how CommonRoad defines a lanelet's centre line).
/// Throws std::invalid_argument when the sizes differ.
[[nodiscard]] std::vector<Vec2> pointwise_mean(std::span<const Vec2> a, std::span<const Vec2> b);

/// Signed area (shoelace formula): positive for counter-clockwise vertex order.
[[nodiscard]] double signed_area(std::span<const Vec2> ring);

}  // namespace frenetix
