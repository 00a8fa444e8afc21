#include <cmath>

#include <checks/kinematic.hpp>

namespace frenetix::checks {

std::string_view to_string(Infeasibility r) {
    switch (r) {
        case Infeasibility::none:
            return "none";
        case Infeasibility::out_of_domain:
            return "out_of_domain";
        case Infeasibility::negative_speed:
            return "negative_speed";
        case Infeasibility::velocity:
            return "velocity";
        case Infeasibility::acceleration:
            return "acceleration";
        case Infeasibility::curvature:
            return "curvature";
        case Infeasibility::curvature_rate:
            return "curvature_rate";
        case Infeasibility::yaw_rate:
            return "yaw_rate";
        case Infeasibility::friction:
            return "friction";
    }
    return "?";
}

Infeasibility check_kinematics(const VehicleParameters& p, double dt, const KinematicView& t) {
    const std::size_t n = t.v.size();
    const double kappa_max = p.kappa_max() * (1.0 + 1e-9);
    const double a_max = p.a_max * (1.0 + 1e-9);
    const double inv_dt = 1.0 / dt;
    // One pass per limit, cheapest and most selective first; each stops at its first violation.
    for (std::size_t i = 0; i < n; ++i) {
        if (t.v[i] < p.v_min || t.v[i] > p.v_max)
            return Infeasibility::velocity;
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (t.a[i] < -a_max || t.a[i] > p.max_acceleration(t.v[i]) * (1.0 + 1e-9)) {
            return Infeasibility::acceleration;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (std::abs(t.kappa[i]) > kappa_max)
            return Infeasibility::curvature;
    }
    for (std::size_t i = 1; i < n; ++i) {
        const double rate = (t.kappa[i] - t.kappa[i - 1]) * inv_dt;
        const double mid = 0.5 * (t.kappa[i] + t.kappa[i - 1]);
        if (rate > p.kappa_rate_max(mid) * (1.0 + 1e-9) ||
            rate < p.kappa_rate_min(mid) * (1.0 + 1e-9)) {
            return Infeasibility::curvature_rate;
        }
    }
    for (std::size_t i = 1; i < n; ++i) {
        const double yaw_rate = (t.theta[i] - t.theta[i - 1]) * inv_dt;
        const double v_mid = 0.5 * (std::abs(t.v[i]) + std::abs(t.v[i - 1]));
        if (std::abs(yaw_rate) > kappa_max * v_mid + 1e-9)
            return Infeasibility::yaw_rate;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double lateral = t.v[i] * t.v[i] * t.kappa[i];  // v * yaw rate, yaw rate = v kappa
        if (t.a[i] * t.a[i] + lateral * lateral > a_max * a_max)
            return Infeasibility::friction;
    }
    return Infeasibility::none;
}

}  // namespace frenetix::checks
