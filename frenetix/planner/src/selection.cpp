#include <algorithm>
#include <atomic>
#include <vector>

#include <planner/selection.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frenetix::planner {

Selection select_collision_free(const Evaluator& e, const prediction::Occupancy& world,
                                int first_step, const checks::EgoFootprint& ego,
                                std::size_t batch) {
    Selection sel;
    const auto& ranking = e.result().ranking;
    const std::size_t feasible = e.result().feasible;
    std::vector<std::uint8_t> hit(std::max<std::size_t>(batch, 1));
    for (std::size_t begin = 0; begin < feasible; begin += batch) {
        const std::size_t end = std::min(feasible, begin + batch);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 4),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  const std::size_t c = ranking[k];
                                  hit[k - begin] =
                                      checks::first_collision(world, first_step, e.x(c), e.y(c),
                                                              e.theta(c), ego)
                                          .has_value();
                              }
                          });
        for (std::size_t k = begin; k < end; ++k) {
            ++sel.checked;
            if (hit[k - begin]) {
                ++sel.colliding;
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
