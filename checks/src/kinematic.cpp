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
        case Infeasibility::not_finite:
            return "not_finite";
    }
    return "?";
}

KinematicLimits::KinematicLimits(const VehicleParameters& p, double dt)
    : v_min(p.v_min),
      v_max(p.v_max),
      a_max(p.a_max * (1.0 + 1e-9)),
      a_cap(p.a_max),
      v_switch(p.v_switch),
      kappa_max(p.kappa_max() * (1.0 + 1e-9)),
      wheelbase(p.wheelbase()),
      v_delta_min(p.v_delta_min),
      v_delta_max(p.v_delta_max),
      inv_dt(1.0 / dt) {}

Infeasibility check_step(const VehicleParameters& p, double dt, const KinematicView& t,
                         std::size_t i) {
    return check_step(KinematicLimits(p, dt), t, i);
}

Infeasibility check_kinematics(const VehicleParameters& p, double dt, const KinematicView& t) {
    const KinematicLimits limits(p, dt);
    for (std::size_t i = 0; i < t.v.size(); ++i) {
        if (const Infeasibility r = check_step(limits, t, i); r != Infeasibility::none)
            return r;
    }
    return Infeasibility::none;
}

}  // namespace frenetix::checks
