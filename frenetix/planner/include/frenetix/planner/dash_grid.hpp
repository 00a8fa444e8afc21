#pragma once

#include <cstdint>
#include <vector>

namespace frenetix::planner {

/// The grid of goal dashes (retry.goal_dash_*): open-loop KS runs from the initial state straight
/// into the goal, for goals the receding-horizon Frenet bundle cannot reach by their deadline.
/// A dash holds a lateral offset from the reference (pure pursuit at the vehicle's steering rate)
/// at a fraction of the acceleration the KS limits and the friction circle allow, then, from some
/// step on, turns at a constant curvature (a fraction of what the friction circle allows at that
/// speed) until its centre is in the goal with the goal's heading, speed and time.
/// DEU_B471-1: the goal asks for a heading 0.25 rad across the lane, just past a parked car that
/// the ego must pass on the oncoming lane at the limit of its acceleration, an oncoming truck 0.5 s
/// away; no quintic lateral profile turns that sharply within the friction circle.
struct DashGrid {
    std::vector<double>
        accel_fractions;         ///< of the allowed acceleration, tried in order (empty: off)
    double offset_span_m = 0.0;  ///< held offsets over [-span, span] of the reference
    double offset_step_m = 0.5;  ///< their spacing
    int turns = 0;               ///< turn curvatures per side: k / turns of the friction's
    /// KS steps the search may simulate before it gives up (0: no limit). Work, not time: where it
    /// stops is the same on any machine; a goal far off in time with every turn circling near it
    /// would otherwise cost minutes.
    std::uint64_t max_steps = 0;

    friend bool operator==(const DashGrid&, const DashGrid&) = default;
};

}  // namespace frenetix::planner
