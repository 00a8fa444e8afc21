#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::planner {

/// The public checker's verdict on a solution (checks::check_solution) and its TR1 cost summed
/// over the planning problems, as `frenetix check` reports them.
struct Judgement {
    checks::SolutionVerdict verdict;
    bool cost_computed = true;         ///< false when any problem's TR1 could not be computed
    costs::Tr1Cost cost;               ///< sums of the partial costs and of TR1
    std::vector<std::string> reasons;  ///< the verdict's reasons, then TR1 problems
};

/// `vehicles` is the configs/vehicles folder (each problem's vehicle type is loaded from it).
[[nodiscard]] Judgement judge(const scenario::Scenario& s, const scenario::Solution& sol,
                              const std::filesystem::path& vehicles, const checks::RoadConfig& road,
                              const costs::Tr1Weights& weights);

/// The first failed rule as a status word: solved, collision, infeasible, off_road,
/// goal_not_reached.
[[nodiscard]] std::string verdict_status(const Judgement& j);

}  // namespace frenetix::planner
