#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/checks/collision.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix::checks {

using prediction::OccupancyShape;

std::optional<CollisionHit> first_collision(const prediction::Occupancy& world, int first_step,
                                            std::span<const double> x, std::span<const double> y,
                                            std::span<const double> theta,
                                            const EgoFootprint& ego) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int step = first_step + static_cast<int>(i);
        if (!std::isfinite(0.0 * x[i] + 0.0 * y[i] + 0.0 * theta[i]))
            return CollisionHit{step, -1, true};
        const auto shapes = world.at(step);
        if (shapes.empty())
            continue;
        const Vec2 u{std::cos(theta[i]), std::sin(theta[i])};
        const Vec2 c{x[i] + ego.center_offset * u.x, y[i] + ego.center_offset * u.y};
        const OrientedBox box = OrientedBox::along(c, u, ego.length, ego.width);
        std::optional<CollisionHit> hit;
        for (const OccupancyShape& s : shapes) {
            if (hit && s.obstacle_id >= hit->obstacle_id)
                continue;
            if (!box.aabb().overlaps(s.aabb))
                continue;
            bool contact = false;
            switch (s.kind) {
                case OccupancyShape::Kind::box:
                    contact = box.overlaps(s.box);
                    break;
                case OccupancyShape::Kind::circle:
                    contact = box.overlaps_circle(s.center, s.radius);
                    break;
                case OccupancyShape::Kind::polygon:
                    contact = box.overlaps_polygon(world.polygon(s));
                    break;
            }
            if (contact)
                hit = CollisionHit{step, s.obstacle_id};
        }
        if (hit)
            return hit;
    }
    return std::nullopt;
}

std::string CollisionHit::describe() const {
    if (not_finite)
        return "the state at time step " + std::to_string(step) +
               " has a NaN or infinite position or orientation";
    return "collision with obstacle " + std::to_string(obstacle_id) + " at time step " +
           std::to_string(step);
}

namespace {

double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    if (segments_intersect(a, b, c, d))
        return 0.0;
    return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d),
                     distance_to_segment(c, a, b), distance_to_segment(d, a, b)});
}

/// Distance between the box and a closed ring (0 when they overlap or touch).
double box_ring_distance(const OrientedBox& box, std::span<const Vec2> ring, bool overlap) {
    if (overlap)
        return 0.0;
    const auto& c = box.corners();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < 4; ++e) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
            best = std::min(
                best, segment_distance(c[e], c[(e + 1) % 4], ring[i], ring[(i + 1) % ring.size()]));
        }
    }
    return best;
}

}  // namespace

std::optional<double> min_clearance(const prediction::Occupancy& world, int first_step,
                                    std::span<const double> x, std::span<const double> y,
                                    std::span<const double> theta, const EgoFootprint& ego) {
    std::optional<double> best;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto shapes = world.at(first_step + static_cast<int>(i));
        if (shapes.empty() || !std::isfinite(0.0 * x[i] + 0.0 * y[i] + 0.0 * theta[i]))
            continue;  // reported, not judged: first_collision fails such a state
        const Vec2 c = ahead_of({x[i], y[i]}, theta[i], ego.center_offset);
        const OrientedBox box(c, theta[i], ego.length, ego.width);
        for (const OccupancyShape& s : shapes) {
            double d = 0.0;
            switch (s.kind) {
                case OccupancyShape::Kind::box: {
                    const auto& oc = s.box.corners();
                    d = box_ring_distance(box, {oc.data(), oc.size()}, box.overlaps(s.box));
                    break;
                }
                case OccupancyShape::Kind::circle: {
                    if (box.overlaps_circle(s.center, s.radius))
                        break;
                    const auto& bc = box.corners();
                    double to_box = std::numeric_limits<double>::infinity();
                    for (std::size_t e = 0; e < 4; ++e)
                        to_box =
                            std::min(to_box, distance_to_segment(s.center, bc[e], bc[(e + 1) % 4]));
                    d = std::max(0.0, to_box - s.radius);
                    break;
                }
                case OccupancyShape::Kind::polygon:
                    d = box_ring_distance(box, world.polygon(s),
                                          box.overlaps_polygon(world.polygon(s)));
                    break;
            }
            best = best ? std::min(*best, d) : d;
        }
    }
    return best;
}

}  // namespace frenetix::checks
