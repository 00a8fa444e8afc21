#include <cmath>

#include <frenetix/common/vehicle.hpp>

namespace frenetix {

double VehicleParameters::kappa_max() const {
    return std::tan(delta_max) / wheelbase();
}

double VehicleParameters::max_acceleration(double v) const {
    return v > v_switch ? a_max * v_switch / v : a_max;
}

double VehicleParameters::kappa_rate_max(double kappa) const {
    const double l = wheelbase();
    return v_delta_max * (1.0 + kappa * l * kappa * l) / l;
}

double VehicleParameters::kappa_rate_min(double kappa) const {
    const double l = wheelbase();
    return v_delta_min * (1.0 + kappa * l * kappa * l) / l;
}

VehicleParameters VehicleParameters::from_config(ConfigNode n) {
    VehicleParameters p;
    p.type = n.integer("type");
    p.name = n.text("name");
    p.length = n.real_in("length_m", 0.1, 30.0);
    p.width = n.real_in("width_m", 0.1, 5.0);
    p.a_f = n.real_in("cog_to_front_axle_m", 0.01, 10.0);
    p.b_r = n.real_in("cog_to_rear_axle_m", 0.01, 10.0);
    p.delta_min = n.real_in("steering_angle_min_rad", -1.5, 0.0);
    p.delta_max = n.real_in("steering_angle_max_rad", 0.0, 1.5);
    p.v_delta_min = n.real_in("steering_velocity_min_radps", -10.0, 0.0);
    p.v_delta_max = n.real_in("steering_velocity_max_radps", 0.0, 10.0);
    p.v_min = n.real_in("velocity_min_mps", -100.0, 0.0);
    p.v_max = n.real_in("velocity_max_mps", 0.1, 100.0);
    p.v_switch = n.real_in("velocity_switch_mps", 0.01, 100.0);
    p.a_max = n.real_in("acceleration_max_mps2", 0.1, 50.0);
    n.finish();
    return p;
}

VehicleParameters load_vehicle(const std::filesystem::path& dir, int type) {
    if (type < 1 || type > 3) {
        throw ConfigError("vehicle type " + std::to_string(type) + " is not one of 1, 2, 3");
    }
    const auto file = dir / ("vehicle_" + std::to_string(type) + ".yaml");
    ConfigNode root = ConfigNode::load_file(file);
    VehicleParameters p = VehicleParameters::from_config(root.child("vehicle"));
    root.finish();
    if (p.type != type) {
        throw ConfigError(file.string() + ": vehicle.type is " + std::to_string(p.type) +
                          ", expected " + std::to_string(type));
    }
    return p;
}

}  // namespace frenetix
