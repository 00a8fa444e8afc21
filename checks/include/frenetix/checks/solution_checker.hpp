#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal_miss.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::checks {

/// The verdict of the public checker's rules on a solution; every rule runs, none stops another.
struct SolutionVerdict {
    bool all_problems_solved = false;
    bool initial_state = false;
    bool goal_reached = false;
    bool collision_free = false;
    bool on_road = false;
    bool feasible = false;
    std::vector<std::string> reasons;  ///< one per failed rule and problem, naming the step
    /// The first collision found (of the first problem that has one), for reports that classify
    /// it (a follower running into the ego); nullopt when collision-free.
    std::optional<CollisionHit> first_collision;
    /// Why the first problem that misses its goal misses it (its state nearest to a goal state
    /// and by how much); nullopt when every problem reaches its goal.
    std::optional<GoalMiss> goal_miss;
    /// The smallest gap between an ego box and an obstacle over all problems (0 on contact;
    /// nullopt when no obstacle exists at any solution step). Reported, not judged.
    std::optional<double> min_clearance_m;
    [[nodiscard]] bool valid() const {
        return all_problems_solved && initial_state && goal_reached && collision_free && on_road &&
               feasible;
    }
};

/// Judges `solution` against `scenario` as CommonRoad's valid_solution does: every planning
/// problem solved; first state equal to the initial state (np.allclose: atol 0.1, velocity 2.0,
/// rtol 1e-5); some state in some goal; no collision with obstacles (l x w box centred on each
/// state, discrete per step) nor between ego vehicles; on the road; KS-feasible per state pair.
/// Throws frenetix::ScenarioError when the solution's scenario ID is not the scenario's, and
/// std::invalid_argument for vehicle models other than KS (the only one checked here).
[[nodiscard]] SolutionVerdict check_solution(const scenario::Scenario& scenario,
                                             const scenario::Solution& solution,
                                             const std::filesystem::path& vehicles_dir,
                                             const RoadConfig& road);

}  // namespace frenetix::checks
