#pragma once

#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/curvilinear/frame.hpp>

namespace frenetix::costs {

/// The curvilinear coordinate system the public checker's TR1 cost projects with
/// (commonroad-clcs, Python-binding defaults), reproduced so that the cost terms agree with it
/// to rounding. Its projection differs from the planner's frame (curvilinear/frame.hpp) in ways
/// that move s and d by micrometres to millimetres, and TR1's jerk term differentiates s three
/// times, so the cost needs the checker's own arithmetic:
/// - the reference is extended by three points 0.01 m apart before its start and two after its
///   end (eps2 = 0.01);
/// - each segment carries the tangents at its two vertices (the chord from the previous to the
///   next vertex, one-sided at the ends) and projects a point along the straight line whose
///   direction interpolates the tangents' slopes in the segment's own frame linearly (Hery et
///   al. 2017, Eq. 7): lambda = (x + y m1) / (L - y (m2 - m1)) for the point (x, y) in the
///   segment frame;
/// - d is the distance from the foot point on the chord, signed by the side of the chord; s is
///   the segment's start plus lambda L;
/// - every segment with lambda within 1e-7 of [0, 1] is a candidate, the smallest |d| wins.
/// Whether a point can be projected at all is the checker's projection domain (its default
/// "method 1"): one band of constant width on each side of the whole reference, as wide as the
/// nearest crossing of consecutive vertex normals on that side (less 0.1 m), at most 20 m; a
/// point counts when it lies in the polygon through the band's borders at the vertices (the
/// first and last vertex excluded). A tight turn anywhere therefore narrows the domain
/// everywhere, and the checker cannot compute TR1 for a state outside it.
class ClcsFrame {
  public:
    /// Throws std::invalid_argument when the reference cannot carry a frame (fewer than three
    /// points, coincident points).
    explicit ClcsFrame(const std::vector<Vec2>& reference);

    /// The point's (s, d); status not ok outside the projection domain.
    [[nodiscard]] curvilinear::FrenetPoint to_frenet(Vec2 p) const;

    /// Whether the point lies in the projection domain (cartesian_point_inside_projection_domain;
    /// to_frenet can still fail inside it where no segment's lambda fits).
    [[nodiscard]] bool contains(Vec2 p) const;

    /// Heading of the checker's tangent at s (the normalised interpolation of the segment's
    /// vertex tangents), as `tangent(s)` returns it there.
    [[nodiscard]] double tangent_angle(double s) const;

    /// Arc length of the extended reference.
    [[nodiscard]] double length() const { return seg_s_.back(); }

  private:
    struct Segment {
        Vec2 p1, p2;
        Vec2 t1, t2;    // unit vertex tangents, world frame
        Vec2 tangent;   // unit chord direction
        double length;  // chord length
        double m1, m2;  // vertex tangent slopes in the segment frame
    };
    void build_domain(const std::vector<double>& curvature);

    std::vector<Segment> segments_;
    std::vector<double> seg_s_;  // s at each segment's start, plus the total length
    std::vector<Vec2> domain_;   // the projection domain's border, an open ring
    double min_x_ = 0.0, min_y_ = 0.0, max_x_ = 0.0, max_y_ = 0.0;  // its bounding box
};

}  // namespace frenetix::costs
