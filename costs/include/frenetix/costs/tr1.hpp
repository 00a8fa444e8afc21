#pragma once

#include <span>
#include <vector>

namespace frenetix::costs {

/// scipy.integrate.simpson(y, dx) as of scipy >= 1.11 (the checker pins 1.15.3): composite
/// Simpson for an odd sample count; for an even count, Simpson over the first N - 2 intervals plus
/// h (5 y[N-1] + 8 y[N-2] - y[N-3]) / 12 for the last; the trapezoid for two samples.
[[nodiscard]] double simpson(std::span<const double> y, double dx);

/// numpy.gradient(y, dx) with edge_order 1: central differences inside, one-sided at the ends.
[[nodiscard]] std::vector<double> gradient(std::span<const double> y, double dx);

/// scipy.signal.savgol_filter(y, window, polyorder, mode="interp"): least-squares polynomial of
/// degree `polyorder` over each window of `window` (odd) samples, evaluated at the centre; the
/// first and last window / 2 outputs come from the fit over the first / last window.
[[nodiscard]] std::vector<double> savgol_filter(std::span<const double> y, int window,
                                                int polyorder);

/// The checker's `cleanup_discontinuities` on an s series: a sample more than `tolerance` from the
/// prediction s_prev + s_dot dt is replaced by it (s_dot = v0 at first, then the last accepted
/// difference quotient) and all later samples shift by the same amount.
[[nodiscard]] std::vector<double> cleanup_discontinuities(std::span<const double> s, double v0,
                                                          double dt, double tolerance = 1.0);

/// TR1 partial costs (CommonRoad drivability checker, partial_cost_functions.py):
/// SR: steering rate v_delta,k = (delta_{k+1} - delta_k) / dt, simpson(v_delta^2, dt).
[[nodiscard]] double steering_rate_cost(std::span<const double> steering_angle, double dt);
/// LC: simpson(d^2, dt) of the lateral offsets from the lane centre.
[[nodiscard]] double lane_center_cost(std::span<const double> lateral_offset, double dt);
/// D: c_k = exp(-w_dist * distance_k) (+inf distance: nothing ahead counts, c_k = 0),
/// simpson(c, dt).
[[nodiscard]] double distance_to_obstacles_cost(std::span<const double> distance, double dt,
                                                double w_dist = 0.2);
/// Jlon: cleanup_discontinuities, Savitzky-Golay (order 3, window min(floor(N / 1.5), 13) made
/// odd and smaller, none when <= 4), three gradients, simpson(j^2, dt).
[[nodiscard]] double longitudinal_jerk_cost(std::span<const double> s, double v0, double dt);

}  // namespace frenetix::costs
