#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/planner/dash_grid.hpp>
#include <frenetix/planner/end_hold.hpp>

namespace frenetix::planner {

/// The receding-horizon loop around the planning cycle (`loop` section of planner.yaml).
struct LoopConfig {
    int replan_every_steps = 1;    ///< replan after this many executed steps
    double safety_margin_m = 0.2;  ///< added to the ego box's length and width when planning
    /// Last resort, when no candidate clears the obstacles with safety_margin_m (or, with the
    /// goal's deadline in the horizon, none reaches the goal with it): the sampling levels are
    /// tried again with these smaller margins, in order (0: the bare box; touching still counts
    /// as a collision). The checker accepts any clearance above zero.
    std::vector<double> last_resort_margins_m = {0.1, 0.05, 0.0};
    /// The steering-rate bounds the sampling levels check candidates against, as a multiple of the
    /// vehicle's (1: the real bounds).
    double steering_rate_factor = 4.0;
    /// Relaxed rung (after the densest level): the steering-rate bounds the candidates are
    /// checked against are multiplied by this; execution still clamps to the real bounds, and
    /// replanning from the executed state absorbs the difference (0 disables the rung).
    double relaxed_steering_rate_factor = 16.0;
    /// Densest sampling level searched for a goal-reaching candidate when the goal's deadline
    /// lies within the horizon and the regular choice misses the goal.
    int goal_search_level_max = 2;
    /// Emergency rung: stopping profiles braking at these fractions of a_max, tried in order.
    std::vector<double> emergency_decelerations = {0.5, 0.8, 1.0};
    /// Input-space rung, after the emergency profiles: open-loop KS manoeuvres, every
    /// acceleration (fraction of a_max) with manoeuvre_steering_angles steering targets across
    /// the steering range (0 disables the rung). For starts the Frenet bundle cannot leave, e.g.
    /// heading far off a tightly curved reference.
    std::vector<double> manoeuvre_accelerations = {-1.0, -0.6, -0.3, 0.0, 0.3};
    int manoeuvre_steering_angles = 9;
    /// Start with the steering angle the reference's curvature under the ego asks (within the
    /// friction circle) where the problem gives none, instead of 0. One run's setting: true for
    /// the runs of initial_steering_factors (from_config sets it for the first factor's).
    bool initial_steering_from_reference = true;
    double default_speed_mps = 13.9;  ///< desired speed where the route has no speed limit
    /// Goal timing: arrive no later than this long before the goal's last time step and leave the
    /// region no earlier than this long after its first (seconds).
    double goal_time_margin_s = 1.0;
    /// Desired speed: this times the current speed, raised to what the goal's deadline needs
    /// (1: keep the current speed). See desired_speed(). One run of the loop uses one factor.
    double approach_speed_factor = 1.0;
    /// `frenetix plan` runs the loop once per factor and keeps the valid solution with the lowest
    /// TR1 (the first factor's when none is valid). The first is approach_speed_factor.
    std::vector<double> approach_speed_factors = {1.0, 0.5, 0.75, 0.25};
    /// `frenetix plan` also runs the loop once per entry here (each with every approach factor),
    /// with costs.longitudinal_jerk times the entry: a lighter jerk weight brakes earlier behind
    /// a slower leader, keeping TR1's distance term lower, where the regular one drives smoother.
    /// The first is the regular run's.
    std::vector<double> longitudinal_jerk_factors = {1.0, 0.25, 0.1};
    /// The approach_speed_factors whose runs start steered (initial_steering_from_reference):
    /// a start in a curve with straight wheels fails where a steered one drives on, and the
    /// other runs keep the straight start, which a few scenarios need (best of both kept).
    std::vector<double> initial_steering_factors = {1.0};
    /// Whether the run of approach factor f starts steered.
    [[nodiscard]] bool steered(double f) const;
    /// Goal position: aim this far inside the region along the reference (metres, capped at a
    /// quarter of the region's length).
    double goal_position_margin_m = 5.0;
    /// Steps beyond the goal's last time step the loop may run before giving up (the solution is
    /// then invalid; 0 stops exactly at the deadline).
    int max_extra_steps = 0;
    /// Wall-clock limit per planning problem, seconds (status time_limit beyond it).
    double wall_time_limit_s = 300.0;
    /// Budget of one planning cycle in work units (work_units(CycleWork); 0: none). Once spent,
    /// the ladder climbs no further (no denser level, goal search, relaxed or reduced-margin
    /// rung): a valid plan found so far is kept, else the cheap rungs decide (emergency stop,
    /// manoeuvres, previous plan, brake). Work, not time: the cycles it cuts are the same on any
    /// machine, under any load and with any thread count.
    std::uint64_t cycle_budget_work = 1'900'000;
    /// Candidates per evaluator thread in selection's first parallel batch of collision and road
    /// checks (batches then double, up to 64 times the first). A batch's lowest-ranked pass
    /// wins, so the choice does not depend on it; the speed does: whatever a batch judges past
    /// its winner is wasted, and most cycles' cheapest candidates pass (64 a batch on one thread:
    /// corpus CPU 149 s; 1: 126 s).
    int selection_batch = 1;
    /// Obstacles count for the planner's TR1 distance term when their centre lies within the
    /// widest sampled lateral offset plus this band (TR1 itself counts |d_e - d_o| < 2.8 m).
    double obstacle_band_m = 3.0;
    /// Steps a problem without a goal time runs.
    int steps_without_goal_time = 200;
    /// Margin added to the reach of a cycle (distance the ego can cover in the horizon plus its
    /// length) when obstacles are filtered by whether they can be reached at all.
    double reach_margin_m = 2.0;
    /// A run that only tries the goal dashes of this grid from the initial state (the retry's
    /// last variant sets it; not a key of the loop section): the first that reaches the goal is
    /// the solution, and without one the run ends at once, goal not reached. Empty: a regular run.
    DashGrid goal_dash{};
    /// The end hold every rung's selection prefers (the retry's yield variant sets it; not a key
    /// of the loop section). None: a regular run.
    std::optional<EndHold> end_hold;

    friend bool operator==(const LoopConfig&, const LoopConfig&) = default;
    [[nodiscard]] static LoopConfig from_config(ConfigNode node);
};

}  // namespace frenetix::planner
