#pragma once

#include <array>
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
};
inline constexpr std::size_t kInfeasibilityCount = 9;
[[nodiscard]] std::string_view to_string(Infeasibility r);

using RejectionCounts = std::array<std::size_t, kInfeasibilityCount>;

/// Cartesian channels of one candidate, one value per time step (t = i dt).
struct KinematicView {
    std::span<const double> theta, v, a, kappa;
};

/// Checks point i of a candidate against the KS limits of the vehicle (rates use point i - 1)
/// and returns the first violated limit in the order of the enum. Curvature rate and yaw rate
/// are backward differences over dt; the curvature-rate bound is taken at the mean curvature of
/// the interval. Small tolerances (1e-9 relative) keep values exactly on a limit feasible.
[[nodiscard]] Infeasibility check_step(const VehicleParameters& vehicle, double dt,
                                       const KinematicView& t, std::size_t i);

/// check_step for i = 0, 1, ...: the result of the first point that violates a limit. The
/// evaluator calls check_step while it converts, so it can stop at that point.
[[nodiscard]] Infeasibility check_kinematics(const VehicleParameters& vehicle, double dt,
                                             const KinematicView& t);

}  // namespace frenetix::checks
