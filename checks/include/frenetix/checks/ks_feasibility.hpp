#pragma once

#include <span>
#include <string>

#include <frenetix/common/ks_model.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::checks {

/// The verdict on one pair of consecutive solution states.
struct PairVerdict {
    bool feasible = false;
    KsInput input;                          ///< the reconstructed constant input
    double dx = 0.0, dy = 0.0, dpsi = 0.0;  ///< |integrated - next state| (m, m, rad)
    std::string reason;                     ///< why not (empty when feasible)
};

/// Reconstructs the constant input over dt that takes `from` to `to` (both centre states, as in
/// a solution file), as the public checker does: both states shifted to the rear axle, states on
/// a steering or speed limit moved 1e-7 inward, the input found by bounded least squares on the
/// next state (x, y, delta, v, psi), the model integrated with its constraints. Feasible when
/// the input respects |v_delta| <= v_delta_max and |a| <= a_max (after rounding to 4 decimals),
/// the friction circle a^2 + (v psi_dot)^2 <= a_max^2 holds at `from` with the unclipped a, and
/// round(|dx|, 4) < 0.02 m, round(|dy|, 4) < 0.02 m, round(dpsi, 4) < 0.03 rad.
[[nodiscard]] PairVerdict check_ks_pair(const VehicleParameters& p,
                                        const scenario::SolutionState& from,
                                        const scenario::SolutionState& to, double dt);

struct TrajectoryVerdict {
    bool feasible = true;
    int first_infeasible_time = -1;  ///< time step of the first state of the failing pair
    std::string reason;
};

/// check_ks_pair over consecutive states; stops at the first infeasible pair (as the checker).
[[nodiscard]] TrajectoryVerdict check_ks_trajectory(const VehicleParameters& p,
                                                    std::span<const scenario::SolutionState> states,
                                                    double dt);

}  // namespace frenetix::checks
