#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>

namespace frenetix::checks {
namespace {

double round4(double v) {
    return std::round(v * 1e4) / 1e4;
}

/// Keeps states that sit exactly on a limit strictly inside it (the checker's 1e-7 nudge), so
/// the constrained dynamics do not freeze the state.
KsState nudge(const VehicleParameters& p, KsState s) {
    constexpr double kEps = 1e-7;
    if (s.delta <= p.delta_min)
        s.delta = p.delta_min + kEps;
    if (s.delta >= p.delta_max)
        s.delta = p.delta_max - kEps;
    if (s.v <= p.v_min)
        s.v = p.v_min + kEps;
    if (s.v >= p.v_max)
        s.v = p.v_max - kEps;
    return s;
}

std::array<double, 5> residual(const KsState& a, const KsState& b) {
    return {a.x - b.x, a.y - b.y, a.delta - b.delta, a.v - b.v,
            std::remainder(a.psi - b.psi, kTwoPi)};
}

}  // namespace

PairVerdict check_ks_pair(const VehicleParameters& p, const scenario::SolutionState& from,
                          const scenario::SolutionState& to, double dt) {
    // NaN passes every comparison below as "not beyond the limit": fail such a pair by name.
    for (const auto* st : {&from, &to}) {
        if (const char* field = scenario::non_finite_field(*st)) {
            PairVerdict bad;
            bad.reason = "the state at time step " + std::to_string(st->time) + " has a NaN or " +
                         "infinite " + field;
            return bad;
        }
    }
    const KsState s0 = nudge(p, scenario::ks_state_of(p, from));
    const KsState s1 = scenario::ks_state_of(p, to);
    // Bounded Gauss-Newton on the two inputs, from the finite-difference guess. The bounds are
    // the input limits; a solution on a bound that still misses the next state is infeasible.
    KsInput u{std::clamp((s1.delta - s0.delta) / dt, p.v_delta_min, p.v_delta_max),
              std::clamp((s1.v - s0.v) / dt, -p.a_max, p.a_max)};
    for (int it = 0; it < 30; ++it) {
        const auto r = residual(ks_integrate(p, s0, u, dt), s1);
        std::array<std::array<double, 2>, 5> J{};
        const double h = 1e-6;
        for (int k = 0; k < 2; ++k) {
            KsInput up = u, dn = u;
            (k == 0 ? up.v_delta : up.a) += h;
            (k == 0 ? dn.v_delta : dn.a) -= h;
            const auto rp = residual(ks_integrate(p, s0, up, dt), s1);
            const auto rm = residual(ks_integrate(p, s0, dn, dt), s1);
            for (int i = 0; i < 5; ++i)
                J[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
                    (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2 * h);
        }
        double a11 = 1e-12, a12 = 0, a22 = 1e-12, b1 = 0, b2 = 0;
        for (std::size_t i = 0; i < 5; ++i) {
            a11 += J[i][0] * J[i][0];
            a12 += J[i][0] * J[i][1];
            a22 += J[i][1] * J[i][1];
            b1 += J[i][0] * r[i];
            b2 += J[i][1] * r[i];
        }
        const double det = a11 * a22 - a12 * a12;
        const double d0 = (a22 * b1 - a12 * b2) / det;
        const double d1 = (a11 * b2 - a12 * b1) / det;
        const KsInput next{std::clamp(u.v_delta - d0, p.v_delta_min, p.v_delta_max),
                           std::clamp(u.a - d1, -p.a_max, p.a_max)};
        const bool converged =
            std::abs(next.v_delta - u.v_delta) < 1e-12 && std::abs(next.a - u.a) < 1e-12;
        u = next;
        if (converged)
            break;
    }
    PairVerdict v;
    v.input = u;
    const KsState end = ks_integrate(p, s0, u, dt);
    v.dx = std::abs(end.x - s1.x);
    v.dy = std::abs(end.y - s1.y);
    const double c = std::cos(end.psi) * std::cos(s1.psi) + std::sin(end.psi) * std::sin(s1.psi);
    v.dpsi = std::acos(std::clamp(c, -1.0, 1.0));
    std::ostringstream why;
    const double psi_dot = s0.v * std::tan(s0.delta) / p.wheelbase();
    if (round4(std::abs(u.v_delta)) > p.v_delta_max || round4(std::abs(u.a)) > p.a_max) {
        why << "input out of bounds (v_delta " << u.v_delta << ", a " << u.a << ")";
    } else if (u.a * u.a + (s0.v * psi_dot) * (s0.v * psi_dot) > p.a_max * p.a_max) {
        why << "friction circle exceeded";
    } else if (!(round4(v.dx) < 0.02) || !(round4(v.dy) < 0.02) || !(round4(v.dpsi) < 0.03)) {
        why << "next state not reachable with admissible inputs (dx " << v.dx << " m, dy " << v.dy
            << " m, dpsi " << v.dpsi << " rad)";
    }
    v.reason = why.str();
    v.feasible = v.reason.empty();
    return v;
}

TrajectoryVerdict check_ks_trajectory(const VehicleParameters& p,
                                      std::span<const scenario::SolutionState> states, double dt) {
    TrajectoryVerdict t;
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
        const PairVerdict v = check_ks_pair(p, states[i], states[i + 1], dt);
        if (!v.feasible) {
            t.feasible = false;
            t.first_infeasible_time = states[i].time;
            t.reason = "time step " + std::to_string(states[i].time) + " -> " +
                       std::to_string(states[i + 1].time) + ": " + v.reason;
            return t;
        }
    }
    return t;
}

}  // namespace frenetix::checks
