#pragma once

#include <span>

#include <frenetix/common/config.hpp>

namespace frenetix::costs {

/// Weights of the planner's cost terms (FRENETIX's terms, with its pitfalls fixed: jerk over the
/// whole manoeuvre, not just the first step; every point, not only the second half).
struct CostWeights {
    double lateral_jerk = 0.2;
    double longitudinal_jerk = 0.2;
    double velocity_offset = 1.0;
    double distance_to_reference_path = 5.0;
    double orientation_offset = 0.0;
    double acceleration = 0.0;
    /// TR1's distance-to-obstacles term (obstacles_ahead_cost): the nearest obstacle ahead in
    /// the lane band, exp(-0.2 gap) per second.
    double distance_to_obstacles = 0.0;

    /// Reads the `costs` mapping; every key required, each weight >= 0.
    [[nodiscard]] static CostWeights from_config(ConfigNode node);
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
};

/// The individual terms (unweighted) and their weighted sum, in a fixed order.
struct CostBreakdown {
    double lateral_jerk = 0.0;
    double longitudinal_jerk = 0.0;
    double velocity_offset = 0.0;             ///< dt * sum (v - v_des)^2
    double distance_to_reference_path = 0.0;  ///< dt * sum d^2
    double orientation_offset = 0.0;          ///< dt * sum (theta - theta_ref)^2
    double acceleration = 0.0;                ///< dt * sum a^2
    double total = 0.0;
};

[[nodiscard]] CostBreakdown evaluate_costs(const CostWeights& w, const CostInputs& in);

}  // namespace frenetix::costs
