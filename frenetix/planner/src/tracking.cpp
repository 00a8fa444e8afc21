#include <algorithm>
#include <cmath>

#include <frenetix/planner/tracking.hpp>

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
    const double up =
        std::min({a_friction, p.max_acceleration(s.v) * keep, (p.v_max * keep - s.v) / dt});
    const double down = std::max(-a_friction, -s.v / dt);
    double a = u.a;
    a = std::min(a, std::max(up, 0.0));
    a = std::max(a, std::min(down, 0.0));
    // The next state's lateral acceleration v'^2 tan(delta') / l must stay inside the friction
    // circle too, or the following step has no feasible input: steer no further than that
    // allows, and where the steering rate cannot back off fast enough, slow down within the
    // braking room left.
    auto delta_room = [&](double v_next) {
        return v_next > 1e-6 ? std::atan(a_cap * p.wheelbase() / (v_next * v_next)) : p.delta_max;
    };
    const double room = delta_room(s.v + a * dt);
    const double next = s.delta + vd * dt;
    if (std::abs(next) > room) {
        const double wanted = (std::copysign(room, next) - s.delta) / dt;
        vd = std::clamp(wanted, p.v_delta_min * keep, p.v_delta_max * keep);
        const double reached = std::abs(s.delta + vd * dt);
        if (reached > room) {
            // Slow to the speed at which the reachable angle is inside the circle.
            const double v_ok = std::sqrt(a_cap * p.wheelbase() / std::tan(reached));
            a = std::max((v_ok - s.v) / dt, std::min(down, 0.0));
        }
    }
    return {vd, a};
}

KsInput tracking_input(const VehicleParameters& p, const KsState& s, const TrackingTarget& target,
                       double dt, double margin) {
    const double delta = std::atan(p.wheelbase() * target.kappa);
    const KsInput raw{(delta - s.delta) / dt, (target.v - s.v) / dt};
    return clamp_input(p, s, raw, dt, margin);
}

KsState tracking_step(const VehicleParameters& p, const KsState& s, double v, double kappa,
                      double dt) {
    const TrackingTarget t{0.0, 0.0, 0.0, v, kappa};
    return ks_integrate(p, s, tracking_input(p, s, t, dt), dt, 2);
}

void simulate_tracking(const VehicleParameters& p, const KsState& start, std::span<const double> v,
                       std::span<const double> kappa, double dt, std::span<double> x_out,
                       std::span<double> y_out, std::span<double> theta_out,
                       std::span<double> v_out) {
    KsState s = start;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0)
            s = tracking_step(p, s, v[i], kappa[i], dt);
        x_out[i] = s.x;
        y_out[i] = s.y;
        theta_out[i] = s.psi;
        v_out[i] = s.v;
    }
}

}  // namespace frenetix::planner
