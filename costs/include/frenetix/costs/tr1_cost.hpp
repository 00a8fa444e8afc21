#pragma once

#include <span>
#include <string>

#include <frenetix/common/config.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::costs {

/// TR1 weights: the competition report's [0.01, 22, 8, 5] by default; the public checker's code
/// uses 0.5 for the lane-centre term (selectable in configs/checker.yaml).
struct Tr1Weights {
    double jerk_lon = 0.01;
    double steering_rate = 22.0;
    double distance_obstacles = 8.0;
    double lane_center = 5.0;
    double w_dist = 0.2;
    friend bool operator==(const Tr1Weights&, const Tr1Weights&) = default;
    [[nodiscard]] static Tr1Weights from_config(ConfigNode node);
};

struct Tr1Cost {
    bool computed = false;
    std::string reason;  ///< why the cost could not be computed
    double jerk_lon = 0.0, steering_rate = 0.0, distance_obstacles = 0.0, lane_center = 0.0;
    double total = 0.0;  ///< weighted sum
};

/// TR1 of one solution trajectory, following the drivability checker's partial cost functions:
/// route matching (match_lanelet_route, disc radius w/2.5); runs of successors merged, one
/// curvilinear frame per run in the checker's own projection (lanelet_run_frame, ClcsFrame);
/// switching to the next frame when it is closer laterally and not more than 0.1 rad worse in
/// heading, s kept continuous, and mirrored while the vehicle points more than 90 degrees off
/// the tangent (the checker's "ghost driving"); then Jlon, SR, D (obstacles with a centre within
/// 200 m, |d_e - d_o| < 2.8 m, ahead, distance s_o - s_e - w/2.5) and LC (raw lateral offset),
/// each integrated with scipy's Simpson rule.
[[nodiscard]] Tr1Cost compute_tr1(const scenario::Scenario& s,
                                  std::span<const scenario::SolutionState> states,
                                  double vehicle_width, const Tr1Weights& w);

}  // namespace frenetix::costs
