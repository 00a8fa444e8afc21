#pragma once

#include <span>
#include <string>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/common/vec2.hpp>

namespace frenetix::curvilinear {

/// The driver's line through tight corners: where the lane centre curves more than
/// trigger_curvature, the reference is moved sideways within the lane so that its curvature and
/// above all its curvature rate drop: following a line at speed v takes a steering rate of about
/// wheelbase x dkappa/ds x v, and the KS vehicle has 0.4 rad/s, so the centre line of a 7 m
/// corner caps the speed near 4 m/s where the line a driver takes allows 6. A bound-constrained
/// nonlinear least-squares problem solved by NLopt's L-BFGS.
struct LineOptimiserConfig {
    double trigger_curvature = 0.1;  ///< 1/m; 0: never optimise
    double window_m = 30.0;          ///< the optimised stretch reaches this far beyond a tight part
    /// The line keeps this far from the lane edges (half the widest vehicle plus a margin), m.
    double edge_clearance_m = 0.9;
    double weight_curvature = 1.0;       ///< per (1/m)^2 and m of line
    double weight_curvature_rate = 4.0;  ///< per (1/m^2)^2 and m
    double weight_offset = 0.002;  ///< per m^2 and m: stay at the centre where it costs nothing
    /// The offsets are a cubic B-spline of arc length with controls this far apart, m.
    double control_spacing_m = 2.0;
    int max_evaluations = 3000;

    friend bool operator==(const LineOptimiserConfig&, const LineOptimiserConfig&) = default;
    /// Reads the `line_optimiser` mapping (every key above, each required).
    [[nodiscard]] static LineOptimiserConfig from_config(ConfigNode node);
};

/// Signed curvature of the circle through three points (Menger curvature): positive when c lies
/// to the left of the direction a -> b; 0 for collinear or coincident points.
[[nodiscard]] double menger_curvature(Vec2 a, Vec2 b, Vec2 c);

/// What one optimisation did.
struct LineOptimiserReport {
    bool optimised = false;  ///< some vertex was free to move (the trigger fired)
    std::size_t free_vertices = 0;
    int evaluations = 0;
    std::string result;  ///< NLopt's result code, as text ("" when not run)
    double cost_before = 0.0, cost_after = 0.0;
    double max_offset_m = 0.0;  ///< largest |e_i| of the result
};

/// The optimised line: vertex i of `path` (equally spaced, `spacing` apart) moved by e_i along
/// its normal (left positive), with -room_right[i] + clearance <= e_i <= room_left[i] -
/// clearance (0 always allowed), minimising sum(w_k kappa_i^2 + w_r (dkappa/ds)_i^2 + w_e e_i^2)
/// x spacing over the Menger curvatures of the moved vertices. e is a cubic B-spline of arc
/// length (controls control_spacing_m apart). Only vertices within window_m of one where
/// |kappa| > trigger_curvature move; the path is returned unchanged when there is none (and
/// when the solver fails).
/// The result has the input's vertex count (not resampled).
[[nodiscard]] std::vector<Vec2> optimise_line(std::span<const Vec2> path, double spacing,
                                              std::span<const double> room_left,
                                              std::span<const double> room_right,
                                              const LineOptimiserConfig& config,
                                              LineOptimiserReport* report = nullptr);

/// The unit left normals of a polyline (central differences; one-sided at the ends).
[[nodiscard]] std::vector<Vec2> left_normals(std::span<const Vec2> path);

}  // namespace frenetix::curvilinear
