#include <algorithm>
#include <cmath>

#include <planner/tracking.hpp>

namespace frenetix::planner {

KsInput clamp_input(const VehicleParameters& p, const KsState& s, KsInput u, double dt,
                    double margin) {
    const double keep = 1.0 - margin;
    // Steering: within the rate bounds, and never driving the angle past its limits within the
    // step (the model would clip there, and the checker reconstructs a different input).
    const double d_lo = p.delta_min * keep, d_hi = p.delta_max * keep;
    double vd = std::clamp(u.v_delta, p.v_delta_min * keep, p.v_delta_max * keep);
    if (s.delta + vd * dt > d_hi)
        vd = std::max(0.0, (d_hi - s.delta) / dt);
    if (s.delta + vd * dt < d_lo)
        vd = std::min(0.0, (d_lo - s.delta) / dt);
    // Acceleration: v_switch rule upwards, friction circle with the current lateral part.
    const double yaw_rate = s.v * std::tan(s.delta) / p.wheelbase();
    const double lat = s.v * yaw_rate;
    const double a_cap = p.a_max * keep;
    const double a_friction = std::sqrt(std::max(0.0, a_cap * a_cap - lat * lat));
    const double up = std::min({a_friction, p.max_acceleration(s.v) * keep,
                                (p.v_max * keep - s.v) / dt});
    const double down = std::max(-a_friction, -s.v / dt);
    double a = u.a;
    a = std::min(a, std::max(up, 0.0));
    a = std::max(a, std::min(down, 0.0));
    return {vd, a};
}

KsInput tracking_input(const VehicleParameters& p, const KsState& s, const TrackingTarget& target,
                       double dt, double margin) {
    const double delta = std::atan(p.wheelbase() * target.kappa);
    const KsInput raw{(delta - s.delta) / dt, (target.v - s.v) / dt};
    return clamp_input(p, s, raw, dt, margin);
}

}  // namespace frenetix::planner
