#pragma once

#include <optional>
#include <vector>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/planner/dash_grid.hpp>
#include <frenetix/prediction/occupancy.hpp>

namespace frenetix::planner {

/// Where a dash may not go: the world over the dash's steps, the road, the goal.
struct DashWorld {
    const prediction::Occupancy& occupancy;  ///< covers first_step..last_step
    const checks::DrivableArea& road;
    const checks::PreparedGoal& goal;
    const curvilinear::CurvilinearFrame& frame;
    checks::EgoFootprint box;  ///< the collision and road box (rear-axle reference)
};

/// The first dash of the grid (in the order accel fraction, offset by its distance from the
/// start's, turn step, turn curvature by size, right before left) whose states from `start` at
/// `first_step` stay collision-free and on the road until the first that reaches the goal, by
/// `last_step`; its states after the start (rear axle), the last one in the goal. None: no dash
/// of the grid gets there within grid.max_steps simulated steps. `steps`, when given, is set to
/// the steps simulated. Deterministic: no clock, no threads.
[[nodiscard]] std::optional<std::vector<KsState>> find_dash(
    const VehicleParameters& p, const KsState& start, int first_step, int last_step, double dt,
    const DashGrid& grid, const DashWorld& world, std::uint64_t* steps = nullptr);

/// One step of a dash's hold phase: pure pursuit of the offset `d` of the frame, then the input
/// clamped (clamp_input) with the acceleration scaled by `accel_fraction`.
[[nodiscard]] KsInput hold_input(const VehicleParameters& p, const KsState& s,
                                 const curvilinear::CurvilinearFrame& frame, double d,
                                 double accel_fraction, double dt);

/// One step of a dash's turn: the steering driven towards `delta_target` at the rate bounds,
/// clamped, the acceleration scaled as in hold_input.
[[nodiscard]] KsInput turn_input(const VehicleParameters& p, const KsState& s, double delta_target,
                                 double accel_fraction, double dt);

}  // namespace frenetix::planner
