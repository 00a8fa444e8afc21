#pragma once

#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::scenario {

/// The kinematic single-track state (rear axle) as a solution state (vehicle centre, the
/// convention of CommonRoad solutions) at time step `time`, and back.
[[nodiscard]] SolutionState solution_state_of(const VehicleParameters& p, const KsState& s,
                                              int time);
[[nodiscard]] KsState ks_state_of(const VehicleParameters& p, const SolutionState& st);

}  // namespace frenetix::scenario
