#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/reference_path.hpp>
#include <frenetix/curvilinear/route.hpp>
#include <frenetix/curvilinear/settings.hpp>

namespace frenetix::curvilinear {

/// Everything `frenetix route` says about one planning problem.
struct RouteReport {
    int planning_problem = 0;
    Route route;
    std::optional<CurvilinearFrame> frame;  ///< set when a reference path could be built
    std::string reason;                     ///< why not found / not built (empty when fine)
    double reference_length_m = 0.0;
    double max_curvature = 0.0;
    double max_curvature_rate = 0.0;
    LineOptimiserReport line;  ///< what the corner line optimisation did
    bool initial_in_domain = false;
    /// Every goal state with a position has its region's representative points (shape centres,
    /// points, the centre line of the goal lanelet the route ends in) inside the frame's domain;
    /// true for goals without position.
    bool goal_covered = false;
};

/// Route -> reference path -> frame, with the domain checks of the initial state and the goal.
[[nodiscard]] RouteReport analyze_route(const scenario::Scenario& s,
                                        const scenario::PlanningProblem& p,
                                        const RouteConfig& route_config,
                                        const ReferencePathConfig& path_config,
                                        const FrameConfig& frame_config);
/// The same with the three sections of route.yaml together.
[[nodiscard]] RouteReport analyze_route(const scenario::Scenario& s,
                                        const scenario::PlanningProblem& p,
                                        const RouteSettings& settings);

}  // namespace frenetix::curvilinear
