#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace frenetix::costs {

/// An obstacle's centre in the planner's curvilinear frame.
struct FrenetObstacle {
    double s = 0.0;
    double d = 0.0;
};

/// Obstacle centres per plan step (step i of the plan = absolute step first + i), built once per
/// planning cycle and shared by every candidate.
class ObstaclesAlongPlan {
  public:
    void clear() {
        offsets_.assign(1, 0);
        items_.clear();
    }
    /// Appends the next step's obstacles (kept sorted by s: the cost stops at the first one
    /// ahead in the band).
    void add_step(std::span<const FrenetObstacle> obstacles);
    [[nodiscard]] std::size_t steps() const { return offsets_.size() - 1; }
    /// Step `step`'s obstacles by ascending s.
    [[nodiscard]] std::span<const FrenetObstacle> at(std::size_t step) const {
        return {items_.data() + offsets_[step], offsets_[step + 1] - offsets_[step]};
    }

  private:
    std::vector<std::uint32_t> offsets_{0};
    std::vector<FrenetObstacle> items_;
};

/// TR1's distance-to-obstacles term as the planner can see it (commonroad_dc's
/// `distance_to_obstacles`: per state, the nearest obstacle ahead in the ego's lane band, cost
/// exp(-0.2 * gap)): for step i the obstacles at i with |d_o - d_i| < 2.8 m and s_o > s_i count,
/// gap = s_o - s_i - gap_offset, and the term is dt * sum_i exp(-0.2 * min gap) (0 where nothing
/// counts). `s` and `d` are the ego centre's coordinates per step; steps beyond the table count 0.
[[nodiscard]] double obstacles_ahead_cost(const ObstaclesAlongPlan& obstacles,
                                          std::span<const double> s, std::span<const double> d,
                                          double gap_offset, double dt);

}  // namespace frenetix::costs
