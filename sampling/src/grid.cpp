#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <frenetix/sampling/grid.hpp>

namespace frenetix::sampling {

int SamplingConfig::horizon_steps() const {
    return static_cast<int>(std::lround(horizon / dt));
}

SamplingConfig SamplingConfig::from_config(ConfigNode n) {
    SamplingConfig c;
    c.horizon = n.real_in("horizon_s", 0.1, 30.0);
    c.t_min = n.real_in("t_min_s", 0.01, 30.0);
    c.d_min = n.real_in("d_min_m", -50.0, 50.0);
    c.d_max = n.real_in("d_max_m", -50.0, 50.0);
    c.level_min = n.integer("level_min");
    c.level_max = n.integer("level_max");
    c.base_count = n.integer("base_count");
    c.low_velocity_threshold = n.real_in("low_velocity_threshold_mps", 0.0, 50.0);
    c.velocity_floor = n.real_in("velocity_floor_mps", 0.0, 10.0);
    c.velocity_cap = n.real_in("velocity_cap_mps", 0.1, 100.0);
    c.accel_up_fraction = n.real_in("accel_up_fraction", 0.0, 1.0);
    c.lateral_delays = n.reals("lateral_delays_s");
    for (double d : c.lateral_delays) {
        if (!(d > 0.0 && d < c.horizon))
            n.fail("lateral_delays_s", "each delay must be in (0, horizon_s)");
    }
    n.finish();
    if (c.t_min > c.horizon)
        n.fail("t_min_s", "is longer than horizon_s");
    if (c.d_min > c.d_max)
        n.fail("d_min_m", "is greater than d_max_m");
    if (c.level_min < 0 || c.level_max < c.level_min || c.level_max > 8) {
        n.fail("level_max", "need 0 <= level_min <= level_max <= 8");
    }
    if (c.base_count < 2)
        n.fail("base_count", "must be at least 2");
    return c;
}

std::vector<double> linspace(double lo, double hi, int n) {
    if (n < 1)
        return {};
    if (n == 1)
        return {lo};
    std::vector<double> v(static_cast<std::size_t>(n));
    const double step = (hi - lo) / (n - 1);
    for (int i = 0; i < n; ++i)
        v[static_cast<std::size_t>(i)] = lo + step * i;
    v.back() = hi;
    return v;
}

namespace {
/// The grid with `extra` in it: a grid value within a tenth of a step of it is moved onto it
/// (a near-copy would double every candidate built on it for no new behaviour), otherwise it is
/// added.
std::vector<double> with(std::vector<double> v, double extra) {
    if (v.size() >= 2) {
        const double tol = 0.1 * (v.back() - v.front()) / static_cast<double>(v.size() - 1);
        const auto nearest = std::min_element(v.begin(), v.end(), [&](double a, double b) {
            return std::abs(a - extra) < std::abs(b - extra);
        });
        if (std::abs(*nearest - extra) <= tol) {
            *nearest = extra;
            return v;  // still ascending: the moved value stays between its neighbours
        }
    }
    v.push_back(extra);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}
}  // namespace

SamplingGrid level_grid(const SamplingConfig& c, int level, double v0, double d0,
                        const VehicleParameters& vehicle) {
    if (level < 0 || level > 8)
        throw std::invalid_argument("sampling level must be in 0..8");
    SamplingGrid g;
    // Times on the integer step grid (t = k dt), never accumulated.
    const int n_steps = c.horizon_steps();
    const int first = static_cast<int>(std::lround(c.t_min / c.dt));
    const int stride = std::max(1, static_cast<int>(std::floor(1.0 / (level + 1) / c.dt + 1e-9)));
    for (int k = first; k <= n_steps; k += stride)
        g.end_times.push_back(k * c.dt);
    if (g.end_times.empty() || std::lround(g.end_times.back() / c.dt) != n_steps) {
        g.end_times.push_back(n_steps * c.dt);
    }
    int n = c.base_count;
    for (int i = 0; i < level; ++i)
        n = 2 * n - 1;
    const double v_lo = std::max(c.velocity_floor, v0 - vehicle.a_max * c.horizon);
    const double v_hi = std::min(
        {v0 + c.accel_up_fraction * vehicle.a_max * c.horizon, c.velocity_cap, vehicle.v_max});
    g.end_speeds = with(linspace(v_lo, std::max(v_lo, v_hi), n), std::max(0.0, v0));
    g.end_offsets = with(linspace(c.d_min, c.d_max, n), d0);
    g.lateral_delays = c.lateral_delays;
    g.min_move_time = c.t_min;
    return g;
}

}  // namespace frenetix::sampling
