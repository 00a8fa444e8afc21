#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::cli {

/// The checker's verdict on a solution and its TR1 cost summed over the planning problems.
struct Judgement {
    checks::SolutionVerdict verdict;
    bool cost_computed = true;         ///< false when any problem's TR1 could not be computed
    costs::Tr1Cost cost;               ///< sums of the partial costs and of TR1
    std::vector<std::string> reasons;  ///< the verdict's reasons, then TR1 problems
};

[[nodiscard]] Judgement judge(const scenario::Scenario& s, const scenario::Solution& sol,
                              const std::filesystem::path& vehicles, const checks::RoadConfig& road,
                              const costs::Tr1Weights& weights);

/// `{"TR1", "jerk_lon", "steering_rate", "distance_obstacles", "lane_center"}`, nulls when the
/// cost was not computable.
[[nodiscard]] std::string cost_json(const Judgement& j);

/// The first failed rule as a status word: solved, collision, infeasible, off_road,
/// goal_not_reached.
[[nodiscard]] std::string verdict_status(const Judgement& j);

/// What `plan` and `simulate` print: one JSON object on one line.
struct RunLine {
    std::string benchmark_id, status, message;
    std::size_t steps = 0, cycles = 0, fallbacks = 0;
    std::vector<double> cycle_ms;
    std::string extra;  ///< further `"key": value` members, already formatted (may be empty)
};
[[nodiscard]] std::string run_json(const RunLine& r, const Judgement& j);

}  // namespace frenetix::cli
