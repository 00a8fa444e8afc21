#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <frenetix/planner/judge.hpp>
#include <frenetix/planner/plan_config.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::planner {

/// One receding-horizon run that solve() made, in the order made: which approach factor or
/// retry variant, how it ended and what it cost in wall time (where a scenario's time goes).
struct RunRecord {
    double approach_speed_factor = 0.0;
    std::string retry = "none";  ///< the retry variant ("none": a regular run)
    /// The route's continuation where a goal has no position (route.continuations).
    std::string continuation = "straightest";
    double longitudinal_jerk_factor = 1.0;  ///< loop.longitudinal_jerk_factors' entry
    std::string status;                     ///< run_status of this run
    std::optional<double> tr1;              ///< when valid and computed
    std::size_t steps = 0;                  ///< the longest problem's executed steps
    double seconds = 0.0;                   ///< planning and judging
};

/// What solve() keeps: the run, the public checker's judgement of its solution, and which
/// variant produced it.
struct Solved {
    ScenarioRun run;  ///< the solution and each problem's per-cycle statistics
    Judgement judgement;
    double approach_speed_factor = 0.0;
    std::string retry = "none";  ///< the retry variant that produced it ("none": a regular run)
    std::string continuation = "straightest";  ///< its route's continuation
    double longitudinal_jerk_factor = 1.0;     ///< its costs.longitudinal_jerk factor
    std::vector<std::string> warnings;         ///< what the scenario reader ignored
    std::vector<RunRecord> runs;               ///< every run made, the kept one among them
    /// The wall-clock safety net decided something: a run ended at its time limit, or the time
    /// limit left runs out. Only then can the result depend on the machine and its load.
    bool time_limit_hit = false;
};

/// A run's status word: the first problem's run status that is not goal_reached (collision,
/// time_limit, ...), else the checker's first failed rule (verdict_status).
[[nodiscard]] std::string run_status(const ScenarioRun& run, const Judgement& j);

/// Plans every planning problem of a scenario as `frenetix plan` does: one receding-horizon run
/// per loop.approach_speed_factors entry, the valid one with the lowest TR1 kept (the first
/// factor's when none is valid); only when none is valid, the retry variants in turn until one
/// is. When the first run shows that the initial state itself collides or leaves the road, no
/// further run is made (none could be valid). With a time limit (seconds of wall time for the whole
/// call) every run gets at most what is left of it (loop.wall_time_limit_s lowered; a run that hits
/// it ends with status time_limit and keeps the trajectory driven so far), and no further run
/// starts once it is used up: the best so far is returned. Throws std::invalid_argument when the
/// scenario has no planning problem.
[[nodiscard]] Solved solve(const scenario::Scenario& s, const PlanConfig& cfg,
                           std::optional<double> time_limit_s = std::nullopt);

/// The same for a scenario file (2018b or 2020a) or for scenario XML in memory (`origin` names it
/// in errors). Throws ScenarioError on bad input.
[[nodiscard]] Solved solve_file(const std::filesystem::path& scenario_file, const PlanConfig& cfg,
                                std::optional<double> time_limit_s = std::nullopt);
[[nodiscard]] Solved solve_xml(std::string_view xml, const PlanConfig& cfg,
                               const std::string& origin = "<memory>",
                               std::optional<double> time_limit_s = std::nullopt);

}  // namespace frenetix::planner
