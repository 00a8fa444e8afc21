#pragma once

#include <array>
#include <span>

#include <frenetix/common/vec2.hpp>

namespace frenetix {

/// Axis-aligned bounding box.
struct Aabb {
    double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
    /// Overlap or contact. Written as "not separated", so a NaN bound overlaps everything: a
    /// collision test fed a NaN fails closed (reports contact) instead of passing.
    [[nodiscard]] bool overlaps(const Aabb& o) const {
        return !(min_x > o.max_x || o.min_x > max_x || min_y > o.max_y || o.min_y > max_y);
    }
};

/// An oriented rectangle with its trigonometry, axes, corners and AABB computed once at
/// construction, so that overlap tests do no trigonometry.
class OrientedBox {
  public:
    OrientedBox() = default;
    /// Centre, heading of the length axis, full length and width.
    OrientedBox(Vec2 center, double orientation, double length, double width);
    /// The same box from its heading's unit vector {cos, sin} (callers that have the
    /// trigonometry already, e.g. for the centre ahead of the rear axle, skip computing it twice;
    /// the result is bit-identical given the same cos and sin).
    [[nodiscard]] static OrientedBox along(Vec2 center, Vec2 heading, double length, double width);

    [[nodiscard]] Vec2 center() const { return center_; }
    [[nodiscard]] Vec2 axis_u() const { return u_; }  ///< unit vector along the length
    [[nodiscard]] Vec2 axis_v() const { return v_; }  ///< unit vector along the width
    [[nodiscard]] double half_length() const { return hl_; }
    [[nodiscard]] double half_width() const { return hw_; }
    [[nodiscard]] const std::array<Vec2, 4>& corners() const { return corners_; }
    [[nodiscard]] const Aabb& aabb() const { return aabb_; }

    /// Whether the boxes overlap or touch: AABB reject first, then the 4-axis separating-axis
    /// test. Touching counts as a collision (as in the CommonRoad checker). The overlap tests
    /// report contact when a value of either shape is NaN (they fail closed).
    [[nodiscard]] bool overlaps(const OrientedBox& o) const;
    /// Against a convex polygon (open ring, any orientation): SAT over the box's 2 axes and the
    /// polygon's edge normals.
    [[nodiscard]] bool overlaps_convex(std::span<const Vec2> polygon) const;
    /// Against any simple polygon: edge intersection or containment (exact, no convexity needed).
    [[nodiscard]] bool overlaps_polygon(std::span<const Vec2> polygon) const;
    /// Against a disc.
    [[nodiscard]] bool overlaps_circle(Vec2 center, double radius) const;
    [[nodiscard]] bool contains(Vec2 p) const;

  private:
    Vec2 center_{};
    Vec2 u_{1.0, 0.0}, v_{0.0, 1.0};
    double hl_ = 0.0, hw_ = 0.0;
    std::array<Vec2, 4> corners_{};
    Aabb aabb_{};
};

/// AABB of a point set.
[[nodiscard]] Aabb aabb_of(std::span<const Vec2> points);

/// Whether a polygon (open ring) is convex (collinear runs allowed).
[[nodiscard]] bool is_convex(std::span<const Vec2> ring);

}  // namespace frenetix
