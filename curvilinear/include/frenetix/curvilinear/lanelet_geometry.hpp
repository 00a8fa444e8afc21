#pragma once

#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::curvilinear {

/// The lanelet's area as CommonRoad defines it: right bound followed by the reversed left bound.
[[nodiscard]] std::vector<Vec2> lanelet_polygon(const scenario::Lanelet& l);

/// The region of one goal shape as a polygon (circles as a 32-gon that contains the circle).
[[nodiscard]] bool shape_intersects_lanelet(const scenario::Shape& shape,
                                            const std::vector<Vec2>& lanelet_ring);

/// Whether a point lies inside a shape (boundary included), as the CommonRoad goal check decides.
[[nodiscard]] bool shape_contains(const scenario::Shape& shape, Vec2 p);

/// The lanelet's driving direction near p: the mean of its two bounds' directions at their
/// segments nearest to p (rad).
[[nodiscard]] double lanelet_heading_at(const scenario::Lanelet& l, Vec2 p);

/// IDs (ascending) of the lanelets whose polygon contains p.
[[nodiscard]] std::vector<int> lanelets_containing(const scenario::Scenario& s, Vec2 p);

}  // namespace frenetix::curvilinear
