#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/costs/obstacles_ahead.hpp>

namespace frenetix::costs {

namespace {
// commonroad_dc partial_cost_functions.py distance_to_obstacles: lane band and decay.
constexpr double kLaneBand = 2.8;
constexpr double kDecay = 0.2;
}  // namespace

void ObstaclesAlongPlan::add_step(std::span<const FrenetObstacle> obstacles) {
    const auto first = static_cast<std::ptrdiff_t>(items_.size());
    items_.insert(items_.end(), obstacles.begin(), obstacles.end());
    std::sort(items_.begin() + first, items_.end(),
              [](const FrenetObstacle& a, const FrenetObstacle& b) { return a.s < b.s; });
    offsets_.push_back(static_cast<std::uint32_t>(items_.size()));
}

double obstacles_ahead_cost(const ObstaclesAlongPlan& obstacles, std::span<const double> s,
                            std::span<const double> d, double gap_offset, double dt) {
    const std::size_t n = std::min({s.size(), d.size(), obstacles.steps()});
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const FrenetObstacle& o : obstacles.at(i)) {  // by ascending s
            if (o.s > s[i] && std::abs(o.d - d[i]) < kLaneBand) {
                nearest = o.s - s[i];
                break;
            }
        }
        if (std::isfinite(nearest))
            sum += std::exp(-kDecay * (nearest - gap_offset));
    }
    return dt * sum;
}

}  // namespace frenetix::costs
