#pragma once

#include <cstddef>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/common/vehicle.hpp>

namespace frenetix::sampling {

struct SamplingConfig {
    double dt = 0.1;       ///< s; not in the YAML: the planning loop plans on the scenario's dt
    double horizon = 3.0;  ///< s; every candidate is extended to it
    double t_min = 1.1;    ///< shortest end time, s
    double d_min = -3.0;   ///< lateral end offsets, m
    double d_max = 3.0;
    int level_min = 2;                    ///< first density level tried
    int level_max = 4;                    ///< densest level of the fallback ladder
    int base_count = 3;                   ///< speeds/offsets at level 0; n_{i+1} = 2 n_i - 1
    double low_velocity_threshold = 2.0;  ///< m/s; below it the lateral motion is planned over s
    double velocity_floor = 0.001;        ///< lowest end speed, m/s
    double velocity_cap = 36.0;           ///< highest end speed, m/s (also <= vehicle v_max)
    /// End speeds reach v0 + up_fraction * a_max * horizon upwards and v0 - a_max * horizon down.
    double accel_up_fraction = 0.1666667;  // planner.yaml's figure for 1/6
    /// Lateral moves that begin late: besides the move that starts at once, each end offset is
    /// also reached by one that holds the current offset for each of these delays (s) and then
    /// moves, where at least t_min is left for the move. Empty: none (the regular grid).
    std::vector<double> lateral_delays;

    [[nodiscard]] int horizon_steps() const;
    friend bool operator==(const SamplingConfig&, const SamplingConfig&) = default;
    /// Reads the `sampling` mapping; every key required.
    [[nodiscard]] static SamplingConfig from_config(ConfigNode node);
};

/// End conditions to sample: every candidate is one (T, end speed, end offset) triple.
struct SamplingGrid {
    std::vector<double> end_times;       ///< s, ascending
    std::vector<double> end_speeds;      ///< m/s, ascending
    std::vector<double> end_offsets;     ///< m, ascending
    std::vector<double> lateral_delays;  ///< s (SamplingConfig::lateral_delays)
    double min_move_time = 0.0;          ///< a delayed move keeps at least this long to move
    /// The lateral profiles per end time: every offset at once, and once per delay that leaves
    /// min_move_time.
    [[nodiscard]] std::size_t lateral_count(double end_time) const {
        std::size_t n = 1;
        for (double delay : lateral_delays) {
            if (delay > 0.0 && end_time - delay >= min_move_time - 1e-9)
                ++n;
        }
        return n * end_offsets.size();
    }
    [[nodiscard]] std::size_t size() const {
        std::size_t n = 0;
        for (double t : end_times)
            n += end_speeds.size() * lateral_count(t);
        return n;
    }
};

/// `n` evenly spaced values from lo to hi inclusive (numpy.linspace).
[[nodiscard]] std::vector<double> linspace(double lo, double hi, int n);

/// The grid of density level `level` (FRENETIX's levels): end-time step floor(1/(level+1)/dt)
/// steps from t_min, the full horizon always included; 2^level (base-1) + 1 speeds between the
/// reachable bounds and as many offsets in [d_min, d_max], each set united with the current
/// speed v0 and offset d0. With the defaults and v0, d0 off the grid the levels hold 48, 180,
/// 800, 3564, 12716 and 87120 candidates.
[[nodiscard]] SamplingGrid level_grid(const SamplingConfig& c, int level, double v0, double d0,
                                      const VehicleParameters& vehicle);

}  // namespace frenetix::sampling
