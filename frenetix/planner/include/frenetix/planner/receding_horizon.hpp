#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/clock.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/cycle.hpp>
#include <frenetix/planner/run_cache.hpp>
#include <frenetix/planner/settings.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace spdlog {
class logger;
}

namespace frenetix::planner {

/// Called before every planning cycle with the cycle, its request and its world: tests compare
/// and benchmarks replay real cycles here (it may call cycle.plan itself; the loop plans after).
using CycleProbe = std::function<void(PlanningCycle& cycle, const CycleRequest& request,
                                      const prediction::Occupancy& world)>;

/// Everything the loop needs besides the scenario.
struct PlannerSetup {
    PlannerSettings planner;
    curvilinear::RouteSettings route;
    VehicleParameters vehicle;
    /// Where the loop reports fallback cycles (info) and every rung it tried (debug); null:
    /// spdlog's default logger. Give each run its own to keep parallel runs apart.
    std::shared_ptr<spdlog::logger> logger;
    CycleProbe probe;  ///< none: no call
    /// Routes and road shared by the runs of one scenario (solve sets it); none: each run
    /// builds its own.
    std::shared_ptr<RunCache> cache;
    /// The clock of the wall-clock safety net (loop.wall_time_limit_s, solve's time limit); none:
    /// the steady clock. Nothing else in planning reads a clock.
    SecondsClock clock;
};

/// How a planning problem's run ended.
enum class RunStatus { goal_reached, collision, goal_not_reached, no_route, time_limit, aborted };
[[nodiscard]] std::string_view to_string(RunStatus s);

struct ProblemRun {
    int planning_problem_id = 0;
    RunStatus status = RunStatus::goal_not_reached;
    std::string message;                          ///< details of the status
    std::vector<scenario::SolutionState> states;  ///< executed, vehicle centre, from the start
    std::vector<double> cycle_ms;                 ///< wall time of every planning cycle
    std::vector<std::uint64_t> cycle_work;        ///< work units of every planning cycle
    std::size_t cycles = 0;
    std::size_t fallbacks = 0;  ///< cycles that needed a rung beyond the first sampling level
    /// Cycles decided by each rung, indexed by Rung (sampling: the first level chose).
    std::array<std::size_t, kRungCount> decided{};
    std::size_t over_budget = 0;  ///< cycles the cycle budget stopped climbing the ladder
};

/// The world of a cycle: the obstacles' occupancy for the absolute steps [step, step + steps).
using WorldSource =
    std::function<prediction::Occupancy(int step, int steps, const prediction::ReachFilter& reach)>;

/// Called after every planning cycle (for drawing candidates or logging); return false to stop.
using CycleObserver =
    std::function<bool(int step, const PlanningCycle& cycle, const CycleResult& result)>;

/// Called with every newly executed state (an interactive simulation moves the ego and advances
/// the traffic here); return false to stop the run (status aborted, the states so far kept).
using ExecutionHook = std::function<bool(const scenario::SolutionState& executed)>;

/// Drives one planning problem to its goal: route and reference once, then every
/// replan_every_steps a planning cycle from the executed state; the ego follows the plan through
/// the KS model (tracking input, clamped to the limits, integrated), so the executed states are
/// KS-feasible by construction. Stops at the goal, at a collision of the executed state with the
/// world, at the goal's last time step, or at the wall-time limit.
[[nodiscard]] ProblemRun run_problem(const scenario::Scenario& scenario,
                                     const scenario::PlanningProblem& problem,
                                     const PlannerSetup& setup, const checks::DrivableArea& road,
                                     const WorldSource& world, const CycleObserver& observer = {},
                                     const ExecutionHook& executed = {});

/// The ground-truth world of a non-interactive scenario (trajectories, occupancy sets, static
/// obstacles) with the configured prediction for obstacles known only by their state.
[[nodiscard]] WorldSource ground_truth_world(const scenario::Scenario& scenario,
                                             const prediction::PredictionConfig& config);

struct ScenarioRun {
    scenario::Solution solution;
    std::vector<ProblemRun> problems;
};

/// Every planning problem in turn; each later problem sees the executed trajectories of the earlier
/// ones as dynamic obstacles (cooperative scenarios), so the egos do not collide with each other.
[[nodiscard]] ScenarioRun plan_scenario(const scenario::Scenario& scenario,
                                        const PlannerSetup& setup,
                                        const CycleObserver& observer = {});

}  // namespace frenetix::planner
