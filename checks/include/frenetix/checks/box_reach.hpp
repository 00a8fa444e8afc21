#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/common/vehicle.hpp>

namespace frenetix::checks {

/// The resolution of reach_by_arcs: arcs of one length at evenly spaced curvatures up to the
/// steering limit's, deduplicated by cells of rear-axle position and heading.
struct ReachSearch {
    double arc_m = 0.1;                 ///< length of one arc (the rear axle's path)
    double cell_m = 0.1;                ///< position cell
    double heading_cell_rad = 0.02;     ///< heading cell
    int curvatures_per_side = 5;        ///< curvatures k / n x kappa_max, k = -n..n
    bool reverse = false;               ///< arcs backwards too
    std::size_t max_poses = 5'000'000;  ///< poses the search may keep before it gives up
};

/// A pose of the vehicle: rear axle and heading (the KS model's reference).
struct ReachPose {
    Vec2 rear;
    double heading = 0.0;
};

struct ReachResult {
    /// The poses from a start to the first in the goal (empty: none reached).
    std::vector<ReachPose> path;
    std::size_t poses = 0;  ///< poses kept (on the road, in the region, each in its own cell)
    bool complete = false;  ///< the search ran out of poses rather than into max_poses
};

/// Where the vehicle's box can get on the road, ignoring time and traffic: a breadth-first
/// search over short arcs (|curvature| <= kappa_max) from `starts`, every arc's end box inside
/// the road (DrivableArea::contains) and its pose `within` the region, until a pose whose box
/// centre and heading satisfy `goal`. The vehicle may stop between arcs, so the steering rate never
/// binds: this is what a crawl can reach, an upper bound on what any speed can. A path found is
/// real (each end box checked, each arc the vehicle can drive); none found means none at this
/// resolution, for the start poses given. Breadth first; with `to_goal` (a distance of a centre
/// to the goal) best first, the nearest pose expanded first, which finds a far goal without
/// searching the whole road around the start (an unreachable goal is searched as fully either
/// way). Deterministic: no clock, no threads.
[[nodiscard]] ReachResult reach_by_arcs(
    const DrivableArea& road, const VehicleParameters& p, std::span<const ReachPose> starts,
    const std::function<bool(Vec2 centre, double heading)>& goal,
    const std::function<bool(const ReachPose&)>& within, const ReachSearch& search,
    const std::function<double(Vec2 centre)>& to_goal = {});

/// The pose one arc of signed length `length` (negative: backwards) and curvature `kappa` on
/// (exact circular arc of the rear axle; straight for kappa 0).
[[nodiscard]] ReachPose arc_pose(const ReachPose& from, double kappa, double length);

}  // namespace frenetix::checks
