#include <cmath>

#include <frenetix/common/angle.hpp>
#include <frenetix/curvilinear/frenet_state.hpp>

namespace frenetix::curvilinear {

std::string_view to_string(StateStatus s) {
    switch (s) {
        case StateStatus::ok:
            return "ok";
        case StateStatus::out_of_domain:
            return "out_of_domain";
        case StateStatus::reverse:
            return "reverse";
        case StateStatus::low_speed:
            return "low_speed";
    }
    return "?";
}

StateStatus to_arc_form(const FrenetState& in, FrenetStateArc& out, double min_s_dot) {
    out.s = in.s;
    out.s_dot = in.s_dot;
    out.s_ddot = in.s_ddot;
    out.d = in.d;
    if (in.s_dot < -min_s_dot) {
        out.d_prime = out.d_pprime = 0.0;
        return StateStatus::reverse;
    }
    if (in.s_dot <= min_s_dot) {
        out.d_prime = out.d_pprime = 0.0;
        return StateStatus::low_speed;
    }
    out.d_prime = in.d_dot / in.s_dot;
    out.d_pprime = (in.d_ddot - out.d_prime * in.s_ddot) / (in.s_dot * in.s_dot);
    return StateStatus::ok;
}

FrenetState to_time_form(const FrenetStateArc& in) {
    return {in.s,
            in.s_dot,
            in.s_ddot,
            in.d,
            in.d_prime * in.s_dot,
            in.d_pprime * in.s_dot * in.s_dot + in.d_prime * in.s_ddot};
}

StateStatus frenet_to_cartesian(const CurvilinearFrame& frame, const FrenetStateArc& in,
                                CartesianState& out) {
    const Station st = frame.station(in.s);
    if (st.status != FrameStatus::ok) {
        return StateStatus::out_of_domain;
    }
    return frenet_to_cartesian(frame, st, in, out);
}

StateStatus frenet_to_cartesian(const CurvilinearFrame& frame, const Station& station,
                                const FrenetStateArc& in, CartesianState& out) {
    Vec2 p{};
    if (frame.place(station, in.d, p) != FrameStatus::ok) {
        return StateStatus::out_of_domain;
    }
    const ReferenceSample& r = station.ref;
    // With delta = atan2(d', q) and root = hypot(q, d'): cos delta = q / root and
    // tan delta = d' / q (q > 0 in the domain), which turn the relations into
    //   kappa = ((d'' q + A d') / root^2 + kappa_r) / root,  A = kappa_r d' + kappa_r' d
    //   a     = s_ddot root + s_dot^2 root / q (d' (kappa root - kappa_r) - A)
    // so only the heading needs a trigonometric call, and two divisions do (this is the
    // evaluator's innermost arithmetic).
    const double q = 1.0 - r.kappa * in.d;
    const double root = std::sqrt(q * q + in.d_prime * in.d_prime);
    const double inv_root = 1.0 / root;
    const double A = r.kappa * in.d_prime + r.dkappa * in.d;
    const double kappa =
        ((in.d_pprime * q + A * in.d_prime) * inv_root * inv_root + r.kappa) * inv_root;
    out.x = p.x;
    out.y = p.y;
    // d' = 0 (no lateral motion: every candidate's tail after its end time, the straight ones
    // throughout) gives atan2(0, q > 0) = 0: the call, the costliest of the conversion, skipped.
    out.theta = in.d_prime == 0.0 ? r.theta : r.theta + std::atan2(in.d_prime, q);
    out.kappa = kappa;
    out.v = in.s_dot * root;  // s_dot q / cos delta
    out.a = in.s_ddot * root +
            in.s_dot * in.s_dot * root / q * (in.d_prime * (kappa * root - r.kappa) - A);
    return in.s_dot < 0.0 ? StateStatus::reverse : StateStatus::ok;
}

StateStatus frenet_to_cartesian(const CurvilinearFrame& frame, const FrenetState& in,
                                CartesianState& out) {
    FrenetStateArc arc{};
    const StateStatus form = to_arc_form(in, arc);
    if (form == StateStatus::reverse) {
        return form;
    }
    const StateStatus st = frenet_to_cartesian(frame, arc, out);
    return st == StateStatus::ok ? form : st;
}

void frenet_to_cartesian(const CurvilinearFrame& frame, const FrenetArrays& in,
                         const CartesianArrays& out, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
        CartesianState c{};
        out.status[i] = frenet_to_cartesian(frame,
                                            FrenetStateArc{in.s[i], in.s_dot[i], in.s_ddot[i],
                                                           in.d[i], in.d_prime[i], in.d_pprime[i]},
                                            c);
        out.x[i] = c.x;
        out.y[i] = c.y;
        out.theta[i] = c.theta;
        out.v[i] = c.v;
        out.a[i] = c.a;
        out.kappa[i] = c.kappa;
    }
}

StateStatus cartesian_to_frenet(const CurvilinearFrame& frame, const CartesianState& in,
                                FrenetStateArc& out) {
    const FrenetPoint f = frame.to_frenet(Vec2{in.x, in.y});
    if (f.status != FrameStatus::ok) {
        return StateStatus::out_of_domain;
    }
    const ReferenceSample r = frame.at(f.s);
    const double q = 1.0 - r.kappa * f.d;
    // Heading relative to the reference, wrapped to (-pi, pi]: beyond +-90 degrees the vehicle
    // faces against the reference and the Frenet description breaks down.
    const double delta = std::remainder(in.theta - r.theta, kTwoPi);
    const double cos_d = std::cos(delta);
    if (cos_d <= 1e-6) {
        out = {f.s, 0.0, 0.0, f.d, 0.0, 0.0};
        return StateStatus::reverse;
    }
    const double tan_d = std::tan(delta);
    const double d_prime = q * tan_d;
    const double d_pprime = -(r.dkappa * f.d + r.kappa * d_prime) * tan_d +
                            q / (cos_d * cos_d) * (in.kappa * q / cos_d - r.kappa);
    const double s_dot = in.v * cos_d / q;
    const double bracket =
        q * tan_d * (in.kappa * q / cos_d - r.kappa) - (r.dkappa * f.d + r.kappa * d_prime);
    const double s_ddot = (in.a - s_dot * s_dot / cos_d * bracket) * cos_d / q;
    out = {f.s, s_dot, s_ddot, f.d, d_prime, d_pprime};
    return s_dot < 0.0 ? StateStatus::reverse : StateStatus::ok;
}

}  // namespace frenetix::curvilinear
