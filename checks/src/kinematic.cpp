#include <cmath>

#include <frenetix/checks/kinematic.hpp>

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

Infeasibility check_step(const VehicleParameters& p, double dt, const KinematicView& t,
                         std::size_t i) {
    const double v = t.v[i];
    if (v < p.v_min || v > p.v_max)
        return Infeasibility::velocity;
    const double a = t.a[i];
    const double a_max = p.a_max * (1.0 + 1e-9);
    if (a < -a_max || a > p.max_acceleration(v) * (1.0 + 1e-9))
        return Infeasibility::acceleration;
    const double kappa = t.kappa[i];
    const double kappa_max = p.kappa_max() * (1.0 + 1e-9);
    if (std::abs(kappa) > kappa_max)
        return Infeasibility::curvature;
    if (i > 0) {
        const double inv_dt = 1.0 / dt;
        const double rate = (kappa - t.kappa[i - 1]) * inv_dt;
        const double mid = 0.5 * (kappa + t.kappa[i - 1]);
        if (rate > p.kappa_rate_max(mid) * (1.0 + 1e-9) ||
            rate < p.kappa_rate_min(mid) * (1.0 + 1e-9)) {
            return Infeasibility::curvature_rate;
        }
        const double yaw_rate = (t.theta[i] - t.theta[i - 1]) * inv_dt;
        const double v_mid = 0.5 * (std::abs(v) + std::abs(t.v[i - 1]));
        if (std::abs(yaw_rate) > kappa_max * v_mid + 1e-9)
            return Infeasibility::yaw_rate;
    }
    const double lateral = v * v * kappa;  // v * yaw rate with yaw rate = v kappa
    if (a * a + lateral * lateral > a_max * a_max)
        return Infeasibility::friction;
    return Infeasibility::none;
}

Infeasibility check_kinematics(const VehicleParameters& p, double dt, const KinematicView& t) {
    for (std::size_t i = 0; i < t.v.size(); ++i) {
        if (const Infeasibility r = check_step(p, dt, t, i); r != Infeasibility::none)
            return r;
    }
    return Infeasibility::none;
}

}  // namespace frenetix::checks
