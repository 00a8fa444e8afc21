#pragma once

#include <filesystem>
#include <string>

#include <frenetix/common/config.hpp>

namespace frenetix {

/// Parameters of a CommonRoad vehicle for the kinematic single-track (KS) model. Loaded from
/// configs/vehicles/vehicle_<type>.yaml; every key required.
struct VehicleParameters {
    int type = 1;
    std::string name;
    double length = 0.0;                          ///< m
    double width = 0.0;                           ///< m
    double a_f = 0.0;                             ///< centre of gravity to front axle, m
    double b_r = 0.0;                             ///< centre of gravity to rear axle, m
    double delta_min = 0.0, delta_max = 0.0;      ///< steering angle, rad
    double v_delta_min = 0.0, v_delta_max = 0.0;  ///< steering velocity, rad/s
    double v_min = 0.0, v_max = 0.0;              ///< m/s
    double v_switch = 0.0;                        ///< m/s
    double a_max = 0.0;                           ///< m/s^2

    [[nodiscard]] double wheelbase() const { return a_f + b_r; }
    /// Largest path curvature the steering allows: tan(delta_max) / l_wb.
    [[nodiscard]] double kappa_max() const;
    /// Largest positive acceleration at speed v (KS rule: a_max v_switch / v above v_switch).
    [[nodiscard]] double max_acceleration(double v) const;
    /// Bounds of d kappa / dt at curvature kappa, from the steering velocity bounds:
    /// kappa = tan(delta) / l  =>  kappa_dot = delta_dot (1 + (kappa l)^2) / l.
    [[nodiscard]] double kappa_rate_max(double kappa) const;
    [[nodiscard]] double kappa_rate_min(double kappa) const;

    /// Reads the `vehicle` mapping. Throws ConfigError on a missing/unknown key or values that
    /// make no sense (non-positive sizes, inverted bounds).
    [[nodiscard]] static VehicleParameters from_config(ConfigNode node);
};

/// Loads `<dir>/vehicle_<type>.yaml` (types 1, 2, 3).
[[nodiscard]] VehicleParameters load_vehicle(const std::filesystem::path& dir, int type);

}  // namespace frenetix
