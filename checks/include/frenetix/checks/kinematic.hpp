#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <frenetix/common/vehicle.hpp>

namespace frenetix::checks {

/// Why a candidate trajectory is rejected; `none` for a feasible one. Counted per reason.
enum class Infeasibility : std::uint8_t {
    none,
    out_of_domain,   ///< a point left the curvilinear frame's domain
    negative_speed,  ///< s_dot < 0 somewhere (driving backwards along the reference)
    velocity,        ///< v outside [v_min, v_max]
    acceleration,    ///< a outside [-a_max, a_max(v)] (KS v_switch rule)
    curvature,       ///< |kappa| > tan(delta_max) / l_wb
    curvature_rate,  ///< kappa_dot beyond the steering-velocity bound at that curvature
    yaw_rate,        ///< |theta_dot| > kappa_max * v
    friction,        ///< a^2 + (v^2 kappa)^2 > a_max^2
    not_finite,      ///< a value of the point (theta, v, a or kappa) is NaN or infinite
};
inline constexpr std::size_t kInfeasibilityCount = 10;
[[nodiscard]] std::string_view to_string(Infeasibility r);

using RejectionCounts = std::array<std::size_t, kInfeasibilityCount>;

/// Cartesian channels of one candidate, one value per time step (t = i dt).
struct KinematicView {
    std::span<const double> theta, v, a, kappa;
};

/// The vehicle's limits in the form check_step compares them, computed once (the tangent of the
/// steering limit, the tolerances): the evaluator checks millions of points per cycle, and the
/// tangent alone was a sixth of its time when every check recomputed it.
struct KinematicLimits {
    KinematicLimits(const VehicleParameters& vehicle, double dt);
    double v_min, v_max;
    double a_max;  ///< with the 1e-9 relative tolerance
    double a_cap;  ///< a_max without it (the v_switch rule's numerator)
    double v_switch;
    double kappa_max;  ///< tan(delta_max) / l, with the tolerance
    double wheelbase;  ///< l
    double v_delta_min, v_delta_max;
    double inv_dt;
};

/// Checks point i of a candidate against the KS limits of the vehicle (rates use point i - 1)
/// and returns the first violated limit: not_finite first, then in the order of the enum.
/// Curvature rate and yaw rate are backward differences over dt; the curvature-rate bound is
/// taken at the mean curvature of the interval. Small tolerances (1e-9 relative) keep values
/// exactly on a limit feasible. Every test is written as "not within the limit", so a NaN that
/// slipped past the finiteness test could only fail, never pass. Inline: it is the evaluator's
/// innermost check.
[[nodiscard]] inline Infeasibility check_step(const KinematicLimits& p, const KinematicView& t,
                                              std::size_t i) {
    constexpr double tol = 1.0 + 1e-9;
    const double v = t.v[i];
    const double a = t.a[i];
    const double kappa = t.kappa[i];
    // One test for the values used: a sum is finite only if every term is (the products keep
    // one term's infinity from cancelling another's). The rates use the previous point's theta,
    // v and kappa, so a point after a bad one is not feasible either.
    double probe = 0.0 * t.theta[i] + 0.0 * v + 0.0 * a + 0.0 * kappa;
    if (i > 0)
        probe += 0.0 * t.theta[i - 1] + 0.0 * t.v[i - 1] + 0.0 * t.kappa[i - 1];
    if (!std::isfinite(probe))
        return Infeasibility::not_finite;
    if (!(v >= p.v_min && v <= p.v_max))
        return Infeasibility::velocity;
    // The KS v_switch rule, VehicleParameters::max_acceleration's expression.
    const double a_up = v > p.v_switch ? p.a_cap * p.v_switch / v : p.a_cap;
    if (!(a >= -p.a_max && a <= a_up * tol))
        return Infeasibility::acceleration;
    if (!(std::abs(kappa) <= p.kappa_max))
        return Infeasibility::curvature;
    if (i > 0) {
        const double rate = (kappa - t.kappa[i - 1]) * p.inv_dt;
        const double mid = 0.5 * (kappa + t.kappa[i - 1]);
        // VehicleParameters::kappa_rate_max / _min's expression.
        const double l = p.wheelbase;
        const double spread = 1.0 + mid * l * mid * l;
        if (!(rate <= p.v_delta_max * spread / l * tol &&
              rate >= p.v_delta_min * spread / l * tol)) {
            return Infeasibility::curvature_rate;
        }
        const double yaw_rate = (t.theta[i] - t.theta[i - 1]) * p.inv_dt;
        const double v_mid = 0.5 * (std::abs(v) + std::abs(t.v[i - 1]));
        if (!(std::abs(yaw_rate) <= p.kappa_max * v_mid + 1e-9))
            return Infeasibility::yaw_rate;
    }
    const double lateral = v * v * kappa;  // v * yaw rate with yaw rate = v kappa
    if (!(a * a + lateral * lateral <= p.a_max * p.a_max))
        return Infeasibility::friction;
    return Infeasibility::none;
}
/// check_step with the limits computed for this call (tests and one-off checks).
[[nodiscard]] Infeasibility check_step(const VehicleParameters& vehicle, double dt,
                                       const KinematicView& t, std::size_t i);

/// check_step for i = 0, 1, ...: the result of the first point that violates a limit. The
/// evaluator calls check_step while it converts, so it can stop at that point.
[[nodiscard]] Infeasibility check_kinematics(const VehicleParameters& vehicle, double dt,
                                             const KinematicView& t);

}  // namespace frenetix::checks
