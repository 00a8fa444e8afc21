#pragma once

#include <vector>

#include <frenetix/common/oriented_box.hpp>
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

/// A planning problem's goal prepared for many queries (the planner asks for every step of
/// thousands of candidates): lanelet polygons built once, and each goal state's bounding box for
/// a quick "nowhere near" answer. reached() answers exactly as is_goal_reached() does. Holds
/// references to the problem; it must outlive this object.
class PreparedGoal {
  public:
    PreparedGoal(const scenario::PlanningProblem& problem, const scenario::Scenario& scenario);

    [[nodiscard]] bool reached(const GoalQuery& state) const;

    /// False only when no state at a time step in [first, last] whose centre lies within `radius`
    /// of `centre` satisfies any goal state (time interval and position bounds; orientation and
    /// velocity are not looked at, so true does not mean reachable).
    [[nodiscard]] bool may_reach(int first, int last, Vec2 centre, double radius) const;

  private:
    struct Part {
        const scenario::GoalState* goal;
        std::vector<std::vector<Vec2>> lanelet_rings;  ///< of the goal's lanelets, in its order
        bool anywhere;                                 ///< no position constraint
        Aabb bounds;                                   ///< of every shape, point and lanelet
    };
    [[nodiscard]] static bool reached(const GoalQuery& q, const Part& part);
    std::vector<Part> parts_;
};

/// Orientation interval membership modulo 2*pi: the interval [start, end] (end >= start, at most
/// 2*pi wide) contains `angle` when some angle + 2*pi*k lies in it.
[[nodiscard]] bool angle_in_interval(double angle, double start, double end);

}  // namespace frenetix::checks
