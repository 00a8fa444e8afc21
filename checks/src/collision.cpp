#include <cmath>

#include <checks/collision.hpp>

namespace frenetix::checks {

using prediction::OccupancyShape;

std::optional<CollisionHit> first_collision(const prediction::Occupancy& world, int first_step,
                                            std::span<const double> x, std::span<const double> y,
                                            std::span<const double> theta,
                                            const EgoFootprint& ego) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int step = first_step + static_cast<int>(i);
        const auto shapes = world.at(step);
        if (shapes.empty())
            continue;
        const Vec2 c{x[i] + ego.center_offset * std::cos(theta[i]),
                     y[i] + ego.center_offset * std::sin(theta[i])};
        const OrientedBox box(c, theta[i], ego.length, ego.width);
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

}  // namespace frenetix::checks
