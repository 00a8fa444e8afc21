#pragma once

#include <optional>

#include <frenetix/checks/collision.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::checks {

/// How a collision happened, from the obstacle's state at the hit's step relative to the ego's.
struct CollisionKind {
    /// The obstacle drove into the ego from behind: its centre behind the ego's centre along the
    /// ego's heading, its heading within 45 degrees of the ego's, and it at least as fast. In a
    /// simulation with reactive traffic that is a follower that did not brake for the ego.
    bool from_behind = false;
    double closing_speed_mps = 0.0;  ///< the obstacle's speed minus the ego's (along the ego)
};

/// Classifies `hit` (from the checker on `scenario`) given the ego's state at the hit's step.
/// nullopt when the obstacle or its state at that step is not in the scenario (e.g. a
/// non-finite ego pose).
[[nodiscard]] std::optional<CollisionKind> classify_collision(const scenario::Scenario& scenario,
                                                              const CollisionHit& hit,
                                                              const scenario::SolutionState& ego);

}  // namespace frenetix::checks
