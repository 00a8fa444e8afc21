#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <frenetix/curvilinear/frame.hpp>

namespace frenetix::curvilinear {

/// Frenet state in the time domain: s(t) and d(t) with their first two time derivatives.
struct FrenetState {
    double s = 0.0, s_dot = 0.0, s_ddot = 0.0;
    double d = 0.0, d_dot = 0.0, d_ddot = 0.0;
};

/// Frenet state with the lateral offset as a function of arc length: d(s), d' = dd/ds,
/// d'' = d^2d/ds^2 (the low-velocity form, defined at standstill too).
struct FrenetStateArc {
    double s = 0.0, s_dot = 0.0, s_ddot = 0.0;
    double d = 0.0, d_prime = 0.0, d_pprime = 0.0;
};

/// Cartesian state of a point moving along a path: position, heading, speed, acceleration along
/// the path, curvature of the path.
struct CartesianState {
    double x = 0.0, y = 0.0, theta = 0.0, v = 0.0, a = 0.0, kappa = 0.0;
};

enum class StateStatus : std::uint8_t {
    ok,
    out_of_domain,  ///< the position is outside the frame's projection domain
    reverse,        ///< moving against the reference (s_dot < 0), or heading >= 90 deg off it
    low_speed,      ///< time-domain input with s_dot ~ 0: d' and d'' are undefined
};
[[nodiscard]] std::string_view to_string(StateStatus s);

/// Time-domain -> arc-length form: d' = d_dot / s_dot, d'' = (d_ddot - d' s_ddot) / s_dot^2.
/// Returns low_speed (and leaves d' = d'' = 0) when s_dot <= min_s_dot.
[[nodiscard]] StateStatus to_arc_form(const FrenetState& in, FrenetStateArc& out,
                                      double min_s_dot = 1e-3);

/// Exact Werling relations (q = 1 - kappa_r d, delta = atan2(d', q)):
///   theta = theta_r + delta
///   kappa = ((d'' + (kappa_r d' + kappa_r' d) tan delta) cos^2 delta / q + kappa_r) cos delta / q
///   v     = s_dot q / cos delta
///   a     = s_ddot q / cos delta + s_dot^2 / cos delta
///           * (q tan delta (kappa q / cos delta - kappa_r) - (kappa_r' d + kappa_r d'))
[[nodiscard]] StateStatus frenet_to_cartesian(const CurvilinearFrame& frame,
                                              const FrenetStateArc& in, CartesianState& out);

/// The same at the frame's station for in.s, computed before (status ok): the same values bit for
/// bit, without the segment lookup (the evaluator places many offsets at one station).
[[nodiscard]] StateStatus frenet_to_cartesian(const CurvilinearFrame& frame, const Station& station,
                                              const FrenetStateArc& in, CartesianState& out);

/// Time-domain form: to_arc_form, then the exact relations. low_speed (s_dot ~ 0) converts with
/// d' = d'' = 0, i.e. the heading of the reference; use the arc form for standstill manoeuvres.
[[nodiscard]] StateStatus frenet_to_cartesian(const CurvilinearFrame& frame, const FrenetState& in,
                                              CartesianState& out);

/// The exact inverse: projection for (s, d), then d' = q tan delta,
/// d'' = -(kappa_r' d + kappa_r d') tan delta + q / cos^2 delta (kappa q / cos delta - kappa_r),
/// s_dot = v cos delta / q, s_ddot = (a - s_dot^2 / cos delta (...)) cos delta / q.
[[nodiscard]] StateStatus cartesian_to_frenet(const CurvilinearFrame& frame,
                                              const CartesianState& in, FrenetStateArc& out);

/// Structure-of-arrays views for batch conversion (all spans of one size; no allocation).
struct FrenetArrays {
    std::span<const double> s, s_dot, s_ddot, d, d_prime, d_pprime;
};
struct CartesianArrays {
    std::span<double> x, y, theta, v, a, kappa;
    std::span<StateStatus> status;
};
/// frenet_to_cartesian for every index in [begin, end).
void frenet_to_cartesian(const CurvilinearFrame& frame, const FrenetArrays& in,
                         const CartesianArrays& out, std::size_t begin, std::size_t end);

/// Converts the arc-length form back to time derivatives: d_dot = d' s_dot,
/// d_ddot = d'' s_dot^2 + d' s_ddot.
[[nodiscard]] FrenetState to_time_form(const FrenetStateArc& in);

}  // namespace frenetix::curvilinear
