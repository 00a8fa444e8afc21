#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vec2.hpp>

namespace frenetix {

double ks_steering_rate(const VehicleParameters& p, double delta, double v_delta) {
    if ((delta <= p.delta_min && v_delta <= 0.0) || (delta >= p.delta_max && v_delta >= 0.0)) {
        return 0.0;
    }
    return std::clamp(v_delta, p.v_delta_min, p.v_delta_max);
}

double ks_acceleration(const VehicleParameters& p, double v, double a) {
    const double a_pos = v > p.v_switch ? p.a_max * p.v_switch / v : p.a_max;
    if ((v <= p.v_min && a <= 0.0) || (v >= p.v_max && a >= 0.0))
        return 0.0;
    if (a <= -p.a_max)
        return -p.a_max;
    if (a >= a_pos)
        return a_pos;
    return a;
}

KsState ks_derivative(const VehicleParameters& p, const KsState& s, const KsInput& u) {
    return {s.v * std::cos(s.psi), s.v * std::sin(s.psi), ks_steering_rate(p, s.delta, u.v_delta),
            ks_acceleration(p, s.v, u.a), s.v / p.wheelbase() * std::tan(s.delta)};
}

namespace {
KsState axpy(const KsState& s, double h, const KsState& d) {
    return {s.x + h * d.x, s.y + h * d.y, s.delta + h * d.delta, s.v + h * d.v, s.psi + h * d.psi};
}
}  // namespace

KsState ks_integrate(const VehicleParameters& p, const KsState& s0, const KsInput& u, double dt,
                     int substeps) {
    KsState s = s0;
    const double h = dt / substeps;
    // ks_derivative with tan(delta) remembered for the last angle: with a constant steering
    // rate the two midpoint stages have the same angle, often a substep's start the last
    // stage's (the tangent is a fifth of a tracked step's time). Bit for bit ks_derivative.
    double last_delta = std::numeric_limits<double>::quiet_NaN(), last_tan = 0.0;
    auto derivative = [&](const KsState& x) {
        if (!(x.delta == last_delta)) {
            last_delta = x.delta;
            last_tan = std::tan(x.delta);
        }
        return KsState{x.v * std::cos(x.psi), x.v * std::sin(x.psi),
                       ks_steering_rate(p, x.delta, u.v_delta), ks_acceleration(p, x.v, u.a),
                       x.v / p.wheelbase() * last_tan};
    };
    for (int i = 0; i < substeps; ++i) {
        const KsState k1 = derivative(s);
        const KsState k2 = derivative(axpy(s, 0.5 * h, k1));
        const KsState k3 = derivative(axpy(s, 0.5 * h, k2));
        const KsState k4 = derivative(axpy(s, h, k3));
        s = {s.x + h / 6.0 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
             s.y + h / 6.0 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
             s.delta + h / 6.0 * (k1.delta + 2 * k2.delta + 2 * k3.delta + k4.delta),
             s.v + h / 6.0 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
             s.psi + h / 6.0 * (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi)};
    }
    return s;
}

KsState centre_to_rear(const VehicleParameters& p, double x, double y, double delta, double v,
                       double psi) {
    const Vec2 rear = ahead_of({x, y}, psi, -p.b_r);
    return {rear.x, rear.y, delta, v, psi};
}

void rear_to_centre(const VehicleParameters& p, const KsState& s, double& x, double& y) {
    const Vec2 c = ahead_of({s.x, s.y}, s.psi, p.b_r);
    x = c.x;
    y = c.y;
}

}  // namespace frenetix
