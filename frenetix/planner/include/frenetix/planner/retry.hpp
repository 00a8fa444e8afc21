#pragma once

#include <optional>
#include <string>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/planner/dash_grid.hpp>
#include <frenetix/planner/end_hold.hpp>
#include <frenetix/sampling/grid.hpp>

namespace frenetix::planner {

/// A sampling variant to plan a scenario again with.
struct RetryVariant {
    std::string name;  ///< e.g. "accel_up_fraction 0.5", reported by `plan`
    sampling::SamplingConfig sampling;
    bool initial_steering_from_reference = false;  ///< LoopConfig's, for this variant
    /// LoopConfig::goal_search_level_max for this variant (none: the regular one).
    std::optional<int> goal_search_level_max;
    /// LoopConfig::approach_speed_factor for this variant (none: the first regular factor).
    std::optional<double> approach_speed_factor;
    /// LoopConfig::goal_dash for this variant (none: a regular run).
    std::optional<DashGrid> goal_dash;
    /// LoopConfig::end_hold for this variant (none: a regular run).
    std::optional<EndHold> end_hold;
};

/// Second chances (`retry` section of planner.yaml): when no run of loop.approach_speed_factors
/// gives a valid solution, `plan` plans the scenario again with each variant in turn (first
/// approach factor) and keeps the first valid one. Each costs a run only where the regular
/// sampling has already failed, so a solved scenario's solution and cost do not change.
struct RetryConfig {
    /// End speeds sampled up to v0 + this x a_max x horizon (0: no such retry): goals whose
    /// deadline needs a quicker start than the regular grid's gentle acceleration.
    double accel_up_fraction = 0.5;
    /// End offsets sampled over [-span, span] (0: no such retry): a lane change across two lanes,
    /// or one begun from an offset.
    double lateral_span_m = 5.0;
    /// Lateral moves that may also begin after these delays (s; empty: no such retry): a lane
    /// change into a gap that opens only after a car has passed.
    std::vector<double> lateral_delays_s = {0.5, 1.0, 1.5};
    /// A variant with the regular sampling that starts with the wheels turned as the reference
    /// curves (LoopConfig::initial_steering_from_reference): the problem gives no steering angle
    /// and the checker compares none. Not tried when the first factor's run started so already.
    /// The other variants start with straight wheels.
    bool initial_steering = true;
    /// A last variant for goals missed by their deadline: the acceleration variant (or the
    /// regular sampling without one) with the deadline's goal search reaching this denser level
    /// (0: no such retry). The goal search is what costs most in a run that fails, every cycle
    /// near the deadline climbing the levels in vain, so regular runs search only sparsely
    /// (loop.goal_search_level_max) and this variant searches densely once the others failed.
    int goal_search_level_max = 4;
    /// A very last variant, for goals missed by their deadline behind traffic: the acceleration
    /// variant (or the regular sampling) with this approach speed factor above 1 (0: no such
    /// retry), so that the desired speed runs ahead of the current one up to the speed limit
    /// (within the goal's deadlines) instead of just meeting the deadline: the ego takes a
    /// zipper merge before the car beside it (ZAM_Zip-1_6) rather than queueing behind it.
    double hurry_speed_factor = 1.5;
    /// The very last variant, for goals that need a manoeuvre no Frenet candidate holds: goal
    /// dashes from the initial state (DashGrid) at these fractions of the allowed acceleration
    /// (empty: no such retry), holding offsets over [-lateral_span_m, lateral_span_m] spaced
    /// goal_dash_offset_step_m, turning at goal_dash_turns curvatures a side, within
    /// goal_dash_max_steps simulated steps.
    std::vector<double> goal_dash_accel_fractions = {0.6, 0.8, 1.0};
    double goal_dash_offset_step_m = 0.5;
    int goal_dash_turns = 12;
    /// KS steps one goal-dash search may simulate (DashGrid::max_steps; 0: no limit).
    int goal_dash_max_steps = 3'000'000;
    /// After the goal dashes, only when the best run so far ends in a collision: a run whose
    /// rungs prefer plans that end where the ego can brake to a stop and stand for this long
    /// (s) clear of the predicted traffic (EndHold; 0: no such retry), braking at
    /// yield_brake_fraction x a_max. A run that stops out of a follower's way beats one that is
    /// hit (solve keeps a collision-free failure over a colliding one).
    double yield_hold_s = 5.0;
    double yield_brake_fraction = 0.5;

    friend bool operator==(const RetryConfig&, const RetryConfig&) = default;
    [[nodiscard]] static RetryConfig from_config(ConfigNode node);
    /// The variants of `base` in the order tried: acceleration and span alone, then both, then
    /// the delays (with the span when set), then the initial steering (unless the first
    /// factor's run was `regular_steered`), then the dense goal search when it is denser than
    /// the regular runs' (`regular_goal_search_level_max`), then the hurry factor's, then the goal
    /// dashes, then the yield run.
    [[nodiscard]] std::vector<RetryVariant> variants(const sampling::SamplingConfig& base,
                                                     int regular_goal_search_level_max,
                                                     bool regular_steered) const;
};

}  // namespace frenetix::planner
