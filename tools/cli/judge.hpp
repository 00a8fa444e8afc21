#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <checks/solution_checker.hpp>
#include <costs/tr1_cost.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::cli {

/// The checker's verdict on a solution and its TR1 cost summed over the planning problems.
struct Judgement {
    checks::SolutionVerdict verdict;
    bool cost_computed = true;  ///< false when any problem's TR1 could not be computed
    costs::Tr1Cost cost;        ///< sums of the partial costs and of TR1
    std::vector<std::string> reasons;  ///< the verdict's reasons, then TR1 problems
};

[[nodiscard]] Judgement judge(const scenario::Scenario& s, const scenario::Solution& sol,
                              const std::filesystem::path& vehicles, const checks::RoadConfig& road,
                              const costs::Tr1Weights& weights);

/// `{"TR1", "jerk_lon", "steering_rate", "distance_obstacles", "lane_center"}`, nulls when the
/// cost was not computable.
[[nodiscard]] std::string cost_json(const Judgement& j);

}  // namespace frenetix::cli
