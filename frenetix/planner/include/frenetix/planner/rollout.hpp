#pragma once

#include <span>
#include <vector>

#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/plan.hpp>

namespace frenetix::planner {

/// One open-loop manoeuvre of the input-space rung: a constant acceleration (fraction of a_max,
/// negative brakes) while the steering angle is driven at the vehicle's rate towards a target
/// (fraction of the steering limit) and then held.
struct Manoeuvre {
    double accel_fraction = 0.0;
    double steer_fraction = 0.0;
};

/// The grid of manoeuvres: every acceleration fraction with `steering_angles` targets spread
/// evenly over [-1, 1] of the steering limit (1: straight on only).
[[nodiscard]] std::vector<Manoeuvre> manoeuvre_grid(std::span<const double> accel_fractions,
                                                    int steering_angles);

/// Drives the manoeuvre from `start` with the KS model for n states (index 0 = start), every
/// input clamped as the tracking controller clamps it (clamp_input), so that tracking the plan
/// reproduces it. Writes the rear-axle plan (x, y, heading, speed, acceleration, path curvature).
void drive_manoeuvre(const VehicleParameters& p, const KsState& start, const Manoeuvre& m,
                     double dt, std::size_t n, Plan& out);

}  // namespace frenetix::planner
