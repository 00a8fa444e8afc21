#pragma once

#include <optional>
#include <span>
#include <string>

#include <frenetix/checks/goal.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::checks {

/// How far one state is from one goal state, per criterion (0: met; absent criteria are met).
struct GoalGap {
    int time_steps = 0;  ///< before the interval (negative) or after it (positive)
    /// The centre's distance to the nearest of the goal's shapes, points and lanelets.
    double position_m = 0.0;
    double orientation_rad = 0.0;  ///< the smallest turn into the interval (modulo 2 pi)
    double velocity_mps = 0.0;     ///< below the interval (negative) or above it (positive)
    [[nodiscard]] int unmet() const;
    /// The unmet criteria, comma-separated: "time", "position", "orientation", "velocity".
    [[nodiscard]] std::string names() const;
};

/// The gaps of `state` to goal state `goal`. A state that is not finite is infinitely far.
[[nodiscard]] GoalGap goal_gap(const GoalQuery& state, const scenario::GoalState& goal,
                               const scenario::Scenario& scenario);

/// Why a trajectory misses its goal: the state nearest to a goal state and its gaps.
struct GoalMiss {
    int goal_state = 0;  ///< index into the problem's goal states
    int time_step = 0;   ///< of the nearest state
    GoalGap gap;
};

/// The state of `states` nearest to a goal state of `problem`: fewest unmet criteria, then the
/// smallest position gap, then time, orientation and velocity gaps (the first state on a tie).
/// nullopt without states or goal states.
[[nodiscard]] std::optional<GoalMiss> nearest_goal_miss(std::span<const GoalQuery> states,
                                                        const scenario::PlanningProblem& problem,
                                                        const scenario::Scenario& scenario);

}  // namespace frenetix::checks
