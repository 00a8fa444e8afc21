#pragma once

#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/obstacle.hpp>
#include <frenetix/scenario/state.hpp>

namespace frenetix::scenario {

/// A state known exactly (no intervals): centre, heading, speed at one time step.
[[nodiscard]] State exact_state(Vec2 centre, double orientation, double velocity, int step);

/// A rectangular obstacle (length x width, centred on its states) whose first state is its
/// initial state and the rest its trajectory, one per time step (empty: none, it stands).
/// What planning and simulation build from known motion: other egos, simulated traffic, test
/// fixtures. Throws std::invalid_argument for an empty state list.
[[nodiscard]] Obstacle rectangle_obstacle(int id, ObstacleRole role, ObstacleType type,
                                          double length, double width, std::vector<State> states);

}  // namespace frenetix::scenario
