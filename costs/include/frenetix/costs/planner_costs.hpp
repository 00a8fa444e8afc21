#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <frenetix/common/config.hpp>

namespace frenetix::costs {

/// Weights of the planner's cost terms, the `costs` section of configs/planner.yaml (FRENETIX's
/// terms, with its pitfalls fixed: jerk over the whole manoeuvre, not just the first step; every
/// point, not only the second half), plus TR1's distance term and the goal window.
struct CostWeights {
    double lateral_jerk = 0.2;
    double longitudinal_jerk = 0.2;
    double velocity_offset = 1.0;
    double distance_to_reference_path = 10.0;
    double orientation_offset = 0.0;
    double acceleration = 0.0;
    double distance_to_obstacles = 60.0;  ///< distance_to_obstacles(), per unit of the term
    double goal_miss = 5.0;               ///< goal_short_by() and goal_past_by(), per m^2
    /// goal_short_by_beyond(), per m^2: a deadline beyond the horizon, the candidate's end speed
    /// held until it (a lane kept behind a slow leader ends at the leader's speed).
    double goal_miss_beyond_horizon = 0.1;

    friend bool operator==(const CostWeights&, const CostWeights&) = default;
    /// Reads the `costs` mapping; every key required, each weight >= 0.
    [[nodiscard]] static CostWeights from_config(ConfigNode node);
};

/// An obstacle's centre in the planner's curvilinear frame.
struct FrenetObstacle {
    double s = 0.0;
    double d = 0.0;
};

/// Obstacle centres per plan step (step i of the plan = absolute step first + i), built once per
/// planning cycle and shared by every candidate.
class ObstaclesAlongPlan {
  public:
    void clear() {
        offsets_.assign(1, 0);
        items_.clear();
    }
    /// Appends the next step's obstacles (kept sorted by s: the term stops at the first one
    /// ahead in the band).
    void add_step(std::span<const FrenetObstacle> obstacles);
    [[nodiscard]] std::size_t steps() const { return offsets_.size() - 1; }
    /// Step `step`'s obstacles by ascending s.
    [[nodiscard]] std::span<const FrenetObstacle> at(std::size_t step) const {
        return {items_.data() + offsets_[step], offsets_[step + 1] - offsets_[step]};
    }

  private:
    std::vector<std::uint32_t> offsets_{0};
    std::vector<FrenetObstacle> items_;
};

/// The goal's arc-length interval and time interval relative to the plan's start, as the planner
/// aims for them: a candidate short of s_lo at t_late, or past s_hi at t_early, pays
/// goal_miss * (metres missed)^2. A time outside [0, horizon] is not checked (the default window
/// checks nothing).
struct GoalWindow {
    double s_lo = 0.0, s_hi = 0.0;  ///< of the plan's reference point (rear axle)
    double t_early = -1.0;          ///< s, relative; < 0: already open
    double t_late = -1.0;           ///< s, relative; beyond the horizon: not checked
};

/// What one candidate offers the cost terms.
struct CostInputs {
    double lateral_jerk_integral = 0.0;       ///< integral of d'''(t)^2 over [0, T]
    double longitudinal_jerk_integral = 0.0;  ///< integral of s'''(t)^2 over [0, T]
    std::span<const double> v;                ///< speed per step
    std::span<const double> a;                ///< acceleration per step
    std::span<const double> d;                ///< lateral offset per step
    std::span<const double> heading_offset;   ///< theta - theta_ref per step
    double desired_speed = 0.0;
    double dt = 0.1;
    /// Distance to obstacles: the table (not owned; null: the term is not evaluated), the ego
    /// centre's s per step, and what is subtracted from each gap (TR1: vehicle width / 2.5).
    const ObstaclesAlongPlan* obstacles = nullptr;
    std::span<const double> s_centre;
    double gap_offset = 0.0;
    /// Goal window: the window, the plan's horizon, and the reference point's s at the window's
    /// t_late and t_early (evaluated by the caller from its longitudinal profile).
    GoalWindow goal;
    double horizon = 0.0;
    double s_at_late = 0.0;
    double s_at_early = 0.0;
};

/// The individual terms (unweighted) and their weighted sum, in a fixed order.
struct CostBreakdown {
    double lateral_jerk = 0.0;
    double longitudinal_jerk = 0.0;
    double velocity_offset = 0.0;             ///< dt * sum (v - v_des)^2
    double distance_to_reference_path = 0.0;  ///< dt * sum d^2
    double orientation_offset = 0.0;          ///< dt * sum (theta - theta_ref)^2
    double acceleration = 0.0;                ///< dt * sum a^2
    double distance_to_obstacles = 0.0;       ///< see distance_to_obstacles()
    double goal_short_by = 0.0;               ///< metres (the term is its square)
    double goal_past_by = 0.0;                ///< metres (the term is its square)
    double goal_short_by_beyond = 0.0;        ///< metres (the term is its square)
    double total = 0.0;
};

// The terms, unweighted.

/// dt * sum_i x_i^2: the reference-path, orientation and acceleration terms.
[[nodiscard]] double squared_sum(std::span<const double> x, double dt);
/// dt * sum_i (v_i - desired)^2.
[[nodiscard]] double velocity_offset(std::span<const double> v, double desired, double dt);
/// TR1's distance-to-obstacles term as the planner can see it (commonroad_dc's
/// `distance_to_obstacles`: per state, the nearest obstacle ahead in the ego's lane band, cost
/// exp(-0.2 * gap)): for step i the obstacles at i with |d_o - d_i| < 2.8 m and s_o > s_i count,
/// gap = s_o - s_i - gap_offset, and the term is dt * sum_i exp(-0.2 * min gap) (0 where nothing
/// counts). `s` and `d` are the ego centre's coordinates per step; steps beyond the table count 0.
[[nodiscard]] double distance_to_obstacles(const ObstaclesAlongPlan& obstacles,
                                           std::span<const double> s, std::span<const double> d,
                                           double gap_offset, double dt);
/// Metres short of the window's s_lo at t_late (0 when t_late is outside [0, horizon]).
[[nodiscard]] double goal_short_by(const GoalWindow& g, double horizon, double s_at_late);
/// Metres short of the window's s_lo at t_late when t_late lies beyond the horizon (0 otherwise):
/// `s_at_late` is then the candidate extrapolated at its end speed, so a candidate that keeps its
/// lane behind a slow leader and would arrive too late at that speed pays for it, where one that
/// overtakes and ends faster pays less (within the horizon goal_short_by() counts instead).
[[nodiscard]] double goal_short_by_beyond(const GoalWindow& g, double horizon, double s_at_late);
/// Metres past the window's s_hi at t_early (0 when t_early is outside [0, horizon]).
[[nodiscard]] double goal_past_by(const GoalWindow& g, double horizon, double s_at_early);

/// Every term and the weighted total. A term whose weight is 0 is not evaluated where that
/// saves work (orientation offsets, obstacles) and adds nothing.
[[nodiscard]] CostBreakdown evaluate_costs(const CostWeights& w, const CostInputs& in);

}  // namespace frenetix::costs
