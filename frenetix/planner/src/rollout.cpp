#include <algorithm>
#include <cmath>

#include <frenetix/planner/rollout.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {

std::vector<Manoeuvre> manoeuvre_grid(std::span<const double> accel_fractions,
                                      int steering_angles) {
    std::vector<Manoeuvre> grid;
    const int n = std::max(steering_angles, 1);
    for (double a : accel_fractions) {
        for (int k = 0; k < n; ++k) {
            const double steer = n == 1 ? 0.0 : -1.0 + 2.0 * k / (n - 1);
            grid.push_back({a, steer});
        }
    }
    return grid;
}

void drive_manoeuvre(const VehicleParameters& p, const KsState& start, const Manoeuvre& m,
                     double dt, std::size_t n, Plan& out) {
    for (auto* channel : {&out.x, &out.y, &out.theta, &out.v, &out.a, &out.kappa})
        channel->resize(n);
    const double delta_target =
        m.steer_fraction >= 0.0 ? m.steer_fraction * p.delta_max : -m.steer_fraction * p.delta_min;
    KsState s = start;
    for (std::size_t i = 0; i < n; ++i) {
        out.x[i] = s.x;
        out.y[i] = s.y;
        out.theta[i] = s.psi;
        out.v[i] = s.v;
        out.kappa[i] = std::tan(s.delta) / p.wheelbase();
        const KsInput u =
            clamp_input(p, s, {(delta_target - s.delta) / dt, m.accel_fraction * p.a_max}, dt);
        out.a[i] = u.a;
        if (i + 1 < n)
            s = ks_integrate(p, s, u, dt);
    }
}

}  // namespace frenetix::planner
