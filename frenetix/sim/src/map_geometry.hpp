#pragma once

#include <vector>

#include <frenetix/common/vec2.hpp>

namespace frenetix::sim {

/// A lane's end across the road: two bound end points, ordered with the node on the left of
/// a -> b (a lane ending there: its left bound's end, then its right's; a lane starting there:
/// its right bound's start, then its left's), as the node's outline runs counter-clockwise.
struct Segment {
    Vec2 a{}, b{};
    /// The lane's outline near the node (its last or first 30 m), which the node's outline must
    /// not cross; empty: the segment moved 10 m away from the node.
    std::vector<Vec2> body{};
};

/// Appends `line` to `out`, leaving out a first point that repeats out's last.
void append_line(std::vector<Vec2>& out, const std::vector<Vec2>& line);

/// The mean of the segments' midpoints.
[[nodiscard]] Vec2 centre_of(const std::vector<Segment>& segments);

/// A node's outline through every lane end at it. At a junction the segments ordered
/// counter-clockwise around their centre and joined; where they all lie on one line, and at a
/// node that is not a junction (edges meeting at one cross-section, splitting or merging), the
/// polyline through the distinct end points in their order along the cross-section and back.
[[nodiscard]] std::vector<Vec2> node_shape(const std::vector<Segment>& segments, bool junction);

/// A point's place along a polyline: arc length of its closest point, signed distance (left
/// positive) and the polyline's heading there.
struct LinePlace {
    double s = 0.0, lateral = 0.0, heading = 0.0, distance = 0.0;
};
[[nodiscard]] LinePlace place_on(const std::vector<Vec2>& line, Vec2 p);

/// The polyline with every two consecutive vertices at least `gap` apart, as netconvert needs
/// them: it drops a vertex within 0.1 m of the one before, which moves the lane by up to the
/// kink there. A close pair becomes its midpoint, both within gap / 2 of the result (an end too:
/// it moves by less than gap / 2, where dropping the vertex beside it would move the lane by up
/// to gap).
[[nodiscard]] std::vector<Vec2> merge_close_vertices(const std::vector<Vec2>& line, double gap);

/// The larger of the two directed Hausdorff distances between polylines (each vertex of one to
/// the other polyline).
[[nodiscard]] double hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace frenetix::sim
