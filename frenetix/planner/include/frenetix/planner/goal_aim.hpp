#pragma once

#include <optional>

#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/loop_config.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::planner {

/// What the loop aims for: where along the reference the goal region lies and when the ego
/// should be there.
struct GoalAim {
    bool has_position = false;
    double s_lo = 0.0, s_hi = 0.0;  ///< arc lengths of the reference inside the goal region
    int t_lo = 0, t_hi = 0;         ///< the goal's time interval (steps)
    std::optional<scenario::RealRange> velocity;
};

/// The aim for a planning problem: its first goal state with a position (else its first goal
/// state). The region's arc-length interval is where the reference line runs inside it; when it
/// never does (a region beside the reference), the projected extent of the region's points.
[[nodiscard]] GoalAim make_goal_aim(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                                    const curvilinear::CurvilinearFrame& frame);

/// The desired speed for a cycle at arc length `s` (of the vehicle centre), speed `v` and time
/// step `step`: of the speeds that enter the goal region (plus the margin) before its last time
/// step and do not leave it before its first, the one closest to the current speed, capped by
/// `v_cap` (speed limit); near the goal, inside the goal's velocity interval.
[[nodiscard]] double desired_speed(const GoalAim& aim, double s, double v, int step, double dt,
                                   double v_cap, double horizon_s, const LoopConfig& config);

/// The goal window for a cycle starting at `step`: the region's interval (shrunk by the position
/// margin) shifted from the vehicle centre to the rear axle (`b_r` behind it), the interval's
/// ends (with the time margin) relative to the cycle start. Weight 0 without a goal position.
[[nodiscard]] costs::GoalWindow goal_window(const GoalAim& aim, int step, double dt, double b_r,
                                            const LoopConfig& config);

}  // namespace frenetix::planner
