#pragma once

#include <frenetix/common/vehicle.hpp>

namespace frenetix {

/// Kinematic single-track state with the reference point on the rear axle (the model's own
/// convention): x_r, y_r, steering angle, speed, heading.
struct KsState {
    double x = 0.0, y = 0.0, delta = 0.0, v = 0.0, psi = 0.0;
};

/// Inputs held constant over a step: steering velocity and longitudinal acceleration.
struct KsInput {
    double v_delta = 0.0, a = 0.0;
};

/// The model's steering constraint: no further turning at a steering limit, v_delta clipped.
[[nodiscard]] double ks_steering_rate(const VehicleParameters& p, double delta, double v_delta);
/// The model's acceleration constraint: v_switch rule (only the positive limit shrinks), none
/// beyond the speed limits, braking clipped at -a_max.
[[nodiscard]] double ks_acceleration(const VehicleParameters& p, double v, double a);

/// d/dt of the state, with both constraints applied inside (as CommonRoad's vehicle models do).
[[nodiscard]] KsState ks_derivative(const VehicleParameters& p, const KsState& s, const KsInput& u);

/// Integrates over dt with `substeps` classical Runge-Kutta steps.
[[nodiscard]] KsState ks_integrate(const VehicleParameters& p, const KsState& s, const KsInput& u,
                                   double dt, int substeps = 10);

/// CommonRoad positions are the vehicle centre; the KS model uses the rear axle b_r behind it.
[[nodiscard]] KsState centre_to_rear(const VehicleParameters& p, double x, double y, double delta,
                                     double v, double psi);
void rear_to_centre(const VehicleParameters& p, const KsState& s, double& x, double& y);

}  // namespace frenetix
