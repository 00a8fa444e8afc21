#pragma once

#include <cstddef>
#include <optional>

#include <planner/evaluator.hpp>

#include <checks/collision.hpp>
#include <prediction/occupancy.hpp>

namespace frenetix::planner {

struct Selection {
    std::optional<std::size_t> candidate;  ///< the chosen candidate index, if any
    std::size_t rank = 0;                  ///< its position in the ranking
    std::size_t checked = 0;               ///< candidates collision-checked
    std::size_t colliding = 0;             ///< of those, how many collided
};

/// Walks the feasible candidates in cost order, collision-checking them in parallel batches of
/// `batch` (TBB's default arena), and returns the cheapest collision-free one. Within a
/// batch the lowest rank wins, so the choice is the same for any thread count. The trajectory's
/// first point is at absolute time step `first_step`.
[[nodiscard]] Selection select_collision_free(const Evaluator& evaluator,
                                              const prediction::Occupancy& world, int first_step,
                                              const checks::EgoFootprint& ego,
                                              std::size_t batch = 64);

}  // namespace frenetix::planner
