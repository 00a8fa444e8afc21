#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <frenetix/planner/cycle.hpp>
#include <frenetix/planner/judge.hpp>
#include <frenetix/planner/receding_horizon.hpp>

namespace frenetix::cli {

using planner::Judgement;

/// `{"TR1", "jerk_lon", "steering_rate", "distance_obstacles", "lane_center"}`, nulls when the
/// cost was not computable.
[[nodiscard]] std::string cost_json(const Judgement& j);

/// What `plan` and `simulate` print: one JSON object on one line.
struct RunLine {
    std::string benchmark_id, status, message;
    std::size_t steps = 0, cycles = 0, fallbacks = 0, over_budget = 0;
    /// Cycles decided per rung of the ladder, in the ladder's order (printed as "rungs").
    std::array<std::size_t, planner::kRungCount> rungs{};
    /// Adds a run's counters (cycles, fallbacks, over_budget, rungs) and its cycles' work.
    void add_counts(const planner::ProblemRun& run);
    std::vector<double> cycle_ms;
    std::vector<std::uint64_t> cycle_work;  ///< work units per cycle (the budget's measure)
    /// The outer wall-clock safety net ended the run or skipped runs (plan --time-limit,
    /// loop.wall_time_limit_s): the result depends on the machine's speed.
    bool time_limit_hit = false;
    std::string extra;  ///< further `"key": value` members, already formatted (may be empty)
};
[[nodiscard]] std::string run_json(const RunLine& r, const Judgement& j);

/// `"collision": null`, or the checker's first collision on `s` classified:
/// `{"obstacle", "step", "from_behind", "closing_speed_mps"}` (from_behind: a follower drove
/// into the ego; null where the obstacle's state at that step is unknown).
[[nodiscard]] std::string collision_json(const scenario::Scenario& s, const Judgement& j,
                                         const scenario::Solution& solution);

/// `"goal_miss": null` when every problem reaches its goal (or one has no goal state), else why the
/// first that misses it does: `{"goal_state", "time_step", "unmet", "time_steps", "position_m",
/// "orientation_rad", "velocity_mps"}`, its state nearest to a goal state and the gaps (0: met;
/// time steps and velocity negative below the interval; "unmet" names the criteria, e.g.
/// "time,position").
[[nodiscard]] std::string goal_miss_json(const Judgement& j);

}  // namespace frenetix::cli
