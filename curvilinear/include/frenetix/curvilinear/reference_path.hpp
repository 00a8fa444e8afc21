#pragma once

#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/curvilinear/line_optimiser.hpp>
#include <frenetix/curvilinear/route.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::curvilinear {

struct ReferencePathConfig {
    /// Vertex spacing of the final path, metres. 0.5 m: the frame's chord-vs-arc heading error is
    /// kappa*h/2 (5 mrad at R = 50 m) and a 300 m route stays at 600 vertices.
    double spacing_m = 0.5;
    /// Control-point spacing of the smoothing cubic B-spline, metres: the spline cuts corners by
    /// about h^2 / (6 R) (0.07 m at R = 10 m for 2 m) while ironing out lanelet-joint kinks.
    double control_spacing_m = 4.0;
    /// Length over which a lane change moves from one centre line to the next.
    double lane_change_length_m = 40.0;
    /// Straight extension beyond both ends of the route.
    double extension_m = 50.0;
    /// The driver's line through tight corners (trigger_curvature 0: never).
    LineOptimiserConfig line;
    /// Take that line (not in the YAML: `plan` sets it for its corner-line runs; every other
    /// user of a route plans on the smoothed centre lines).
    bool corner_line = false;

    /// Reads the `reference_path` mapping (the keys above and the `line_optimiser` mapping, each
    /// required).
    friend bool operator==(const ReferencePathConfig&, const ReferencePathConfig&) = default;
    [[nodiscard]] static ReferencePathConfig from_config(ConfigNode node);
};

/// Smooths and resamples a polyline: arc-length resampling at the control spacing, straight
/// extension at both ends, uniform cubic B-spline (C2: continuous curvature), evaluated at equal
/// arc-length steps. Throws std::invalid_argument for a path shorter than 1 m.
[[nodiscard]] std::vector<Vec2> smooth_path(const std::vector<Vec2>& polyline,
                                            const ReferencePathConfig& config);

/// The route's lane centre lines joined (lane changes as smooth-step blends between the two
/// centre lines over lane_change_length_m), then smooth_path, then, with corner_line and where it
/// curves more than line.trigger_curvature, optimise_line within the route's lanelets.
[[nodiscard]] std::vector<Vec2> build_reference_path(const scenario::Scenario& s,
                                                     const Route& route,
                                                     const ReferencePathConfig& config,
                                                     LineOptimiserReport* report = nullptr);

/// The joined centre lines before smoothing (exposed for tests).
[[nodiscard]] std::vector<Vec2> join_centre_lines(const scenario::Scenario& s, const Route& route,
                                                  const ReferencePathConfig& config);

}  // namespace frenetix::curvilinear
