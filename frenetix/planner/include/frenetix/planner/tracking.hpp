#pragma once

#include <span>

#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>

namespace frenetix::planner {

/// A plan point the ego should be at after one step, in the KS model's reference (rear axle):
/// heading and path curvature of the rear axle, speed.
struct TrackingTarget {
    double x = 0.0, y = 0.0, theta = 0.0, v = 0.0, kappa = 0.0;
};

/// Limits an input to what the vehicle and the CommonRoad checker accept at state s, with a
/// relative margin inside every bound: steering velocity within its bounds (and none past a
/// steering limit), acceleration within the v_switch rule and the friction circle
/// a^2 + (v psi_dot)^2 <= a_max^2 at s, and no reversing (v + a dt >= 0).
[[nodiscard]] KsInput clamp_input(const VehicleParameters& p, const KsState& s, KsInput u,
                                  double dt, double margin = 0.01);

/// The input that takes s to the target over dt: steering velocity to the target's steering
/// angle atan(l kappa), acceleration to its speed, then clamp_input.
[[nodiscard]] KsInput tracking_input(const VehicleParameters& p, const KsState& s,
                                     const TrackingTarget& target, double dt, double margin = 0.01);

/// One step of simulate_tracking: the state after tracking the plan point (v, kappa) from s.
[[nodiscard]] KsState tracking_step(const VehicleParameters& p, const KsState& s, double v,
                                    double kappa, double dt);

/// The path the KS-driven ego actually drives when it tracks a plan from `start`: at every step
/// the tracking input towards the plan's next point (clamped), integrated with the model. Writes
/// n = plan size states (index 0 = start) into the outputs (rear axle); they must hold n values.
void simulate_tracking(const VehicleParameters& p, const KsState& start, std::span<const double> v,
                       std::span<const double> kappa, double dt, std::span<double> x_out,
                       std::span<double> y_out, std::span<double> theta_out,
                       std::span<double> v_out);

}  // namespace frenetix::planner
