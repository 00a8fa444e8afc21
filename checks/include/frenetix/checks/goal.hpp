#pragma once

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::checks {

/// The parts of a vehicle state a goal looks at: the centre position, the heading, the speed and
/// the integer time step.
struct GoalQuery {
    Vec2 position{};
    double orientation = 0.0;
    double velocity = 0.0;
    int time_step = 0;
};

/// Whether the state satisfies one goal state, as CommonRoad's checker decides: time step in the
/// closed interval; the centre point inside any of the goal's shapes or lanelet polygons (boundary
/// counts, the footprint is not used); orientation inside the interval modulo 2*pi; velocity in
/// the closed interval. Absent parts constrain nothing.
[[nodiscard]] bool is_goal_reached(const GoalQuery& state, const scenario::GoalState& goal,
                                   const scenario::Scenario& scenario);

/// Any goal state of the problem (a problem without goal states is never reached).
[[nodiscard]] bool is_goal_reached(const GoalQuery& state, const scenario::PlanningProblem& problem,
                                   const scenario::Scenario& scenario);

/// Orientation interval membership modulo 2*pi: the interval [start, end] (end >= start, at most
/// 2*pi wide) contains `angle` when some angle + 2*pi*k lies in it.
[[nodiscard]] bool angle_in_interval(double angle, double start, double end);

}  // namespace frenetix::checks
