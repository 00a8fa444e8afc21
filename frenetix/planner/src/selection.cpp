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

namespace {

enum : std::uint8_t { pass = 0, collides = 1, leaves_road = 2 };

/// The index of candidate c's first goal state, if it has one.
std::optional<std::size_t> first_goal_state(const Evaluator& e, std::size_t c, int first_step,
                                            const SelectionChecks& checks) {
    if (!checks.reaches_goal)
        return std::nullopt;
    for (std::size_t i = 0; i < e.steps(); ++i) {
        if (checks.reaches_goal(first_step + static_cast<int>(i), e.x(c)[i], e.y(c)[i],
                                e.theta(c)[i], e.v(c)[i]))
            return i;
    }
    return std::nullopt;
}

/// Steps of candidate c that count: up to its first goal state, else all.
std::size_t counted_steps(const Evaluator& e, std::size_t c, int first_step,
                          const SelectionChecks& checks) {
    const auto g = first_goal_state(e, c, first_step, checks);
    return g ? *g + 1 : e.steps();
}

/// Checks `order` (ranking positions) in batches and records the first candidate passing.
void check_in_order(const Evaluator& e, const prediction::Occupancy& world, int first_step,
                    const SelectionChecks& checks, const std::vector<std::size_t>& order,
                    Selection& sel) {
    const auto& ranking = e.result().ranking;
    const std::size_t batch = std::max<std::size_t>(checks.batch, 1);
    std::vector<std::uint8_t> verdict(batch);
    for (std::size_t begin = 0; begin < order.size(); begin += batch) {
        const std::size_t end = std::min(order.size(), begin + batch);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 4),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  const std::size_t c = ranking[order[k]];
                                  const std::size_t n = counted_steps(e, c, first_step, checks);
                                  const auto x = e.x(c).first(n), y = e.y(c).first(n),
                                             th = e.theta(c).first(n);
                                  std::uint8_t v = pass;
                                  if (checks::first_collision(world, first_step, x, y, th,
                                                              checks.ego)) {
                                      v = collides;
                                  } else if (checks.road != nullptr &&
                                             !stays_on_road(*checks.road, x, y, th,
                                                            checks.road_box)) {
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
            sel.candidate = ranking[order[k]];
            sel.rank = order[k];
            return;
        }
    }
}

}  // namespace

Selection select_collision_free(const Evaluator& e, const prediction::Occupancy& world,
                                int first_step, const SelectionChecks& checks) {
    Selection sel;
    const auto& ranking = e.result().ranking;
    const std::size_t feasible = e.result().feasible;
    // Candidates that reach the goal within the horizon come first (in cost order): the goal is
    // the point of the run, the costs only choose among ways of getting there.
    if (checks.reaches_goal) {
        std::vector<std::uint8_t> reaches(feasible, 0);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, feasible, 64),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  reaches[k] =
                                      first_goal_state(e, ranking[k], first_step, checks)
                                          .has_value();
                              }
                          });
        std::vector<std::size_t> first;
        for (std::size_t k = 0; k < feasible; ++k) {
            if (reaches[k])
                first.push_back(k);
        }
        if (!first.empty()) {
            check_in_order(e, world, first_step, checks, first, sel);
            if (sel.candidate)
                return sel;
        }
    }
    std::vector<std::size_t> all(feasible);
    for (std::size_t k = 0; k < feasible; ++k)
        all[k] = k;
    check_in_order(e, world, first_step, checks, all, sel);
    return sel;
}

}  // namespace frenetix::planner
