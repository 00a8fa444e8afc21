#include <algorithm>
#include <cmath>
#include <vector>

#include <planner/selection.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frenetix::planner {

bool stays_on_road(const checks::DrivableArea& road, std::span<const double> x,
                   std::span<const double> y, std::span<const double> theta,
                   const checks::EgoFootprint& box) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 c{x[i] + box.center_offset * std::cos(theta[i]),
                     y[i] + box.center_offset * std::sin(theta[i])};
        if (!road.contains(OrientedBox(c, theta[i], box.length, box.width)))
            return false;
    }
    return true;
}

Selection select_collision_free(const Evaluator& e, const prediction::Occupancy& world,
                                int first_step, const SelectionChecks& checks) {
    enum : std::uint8_t { pass = 0, collides = 1, leaves_road = 2 };
    Selection sel;
    const auto& ranking = e.result().ranking;
    const std::size_t feasible = e.result().feasible;
    const std::size_t batch = std::max<std::size_t>(checks.batch, 1);
    std::vector<std::uint8_t> verdict(batch);
    for (std::size_t begin = 0; begin < feasible; begin += batch) {
        const std::size_t end = std::min(feasible, begin + batch);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 4),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  const std::size_t c = ranking[k];
                                  std::uint8_t v = pass;
                                  if (checks::first_collision(world, first_step, e.x(c), e.y(c),
                                                              e.theta(c), checks.ego)) {
                                      v = collides;
                                  } else if (checks.road != nullptr &&
                                             !stays_on_road(*checks.road, e.x(c), e.y(c),
                                                            e.theta(c), checks.road_box)) {
                                      v = leaves_road;
                                  }
                                  verdict[k - begin] = v;
                              }
                          });
        for (std::size_t k = begin; k < end; ++k) {
            ++sel.checked;
            if (verdict[k - begin] == collides) {
                ++sel.colliding;
                continue;
            }
            if (verdict[k - begin] == leaves_road) {
                ++sel.off_road;
                continue;
            }
            sel.candidate = ranking[k];
            sel.rank = k;
            return sel;
        }
    }
    return sel;
}

}  // namespace frenetix::planner
