#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/frenet_state.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/loop_config.hpp>
#include <frenetix/planner/plan.hpp>
#include <frenetix/planner/projection_memo.hpp>
#include <frenetix/planner/rollout.hpp>
#include <frenetix/planner/selection.hpp>
#include <frenetix/prediction/occupancy.hpp>

namespace spdlog {
class logger;
}

namespace frenetix::planner {

/// Which rung of the fallback ladder produced the plan.
enum class Rung {
    sampling,
    densified,
    reduced_margin,
    relaxed,
    emergency,
    manoeuvre,
    previous_plan,
    brake
};
inline constexpr std::size_t kRungCount = 8;
[[nodiscard]] std::string_view to_string(Rung r);

/// One rung tried: what it sampled and why its candidates were rejected.
struct RungLog {
    std::string name;  ///< "level 2", "emergency 0.8", ...
    std::size_t sampled = 0, feasible = 0, colliding = 0, off_road = 0;
    checks::RejectionCounts rejections{};
    bool chosen = false;
};

struct CycleResult {
    Rung rung = Rung::brake;
    Plan plan;                   ///< empty for Rung::brake and Rung::previous_plan
    std::vector<RungLog> rungs;  ///< in the order tried
    bool start_in_frame = true;  ///< false: the ego's state has no Frenet form (out of domain)
    bool reaches_goal = false;   ///< the plan reaches the goal within the horizon
    double margin_m = 0.0;       ///< the collision margin the plan was checked with
    bool over_budget = false;    ///< the cycle budget stopped the ladder climbing
    CycleWork work;              ///< what the cycle did (the budget's measure)
};

/// The one-step inputs of a planning cycle besides the world.
struct CycleRequest {
    KsState ego;                ///< executed state (rear axle)
    double acceleration = 0.0;  ///< the ego's current longitudinal acceleration
    int step = 0;               ///< absolute time step of `ego`
    double desired_speed = 0.0;
    costs::GoalWindow goal;  ///< the goal's window (not used by the emergency rung)
    /// The goal's last time step lies within the horizon: when the first level's choice does not
    /// reach the goal, the denser levels are searched for one that does before settling.
    bool goal_due = false;
};

/// One planning cycle on a fixed reference: sampling from the configured level, densification up
/// to level_max, then the emergency stopping profiles; every candidate kinematically checked,
/// the cheapest collision-free and on-road one chosen. Owns its evaluator (arena allocated once).
class PlanningCycle {
  public:
    PlanningCycle(const curvilinear::CurvilinearFrame& frame, const VehicleParameters& vehicle,
                  const sampling::SamplingConfig& sampling, const costs::CostWeights& weights,
                  const EvaluatorConfig& evaluator, const LoopConfig& loop,
                  const checks::DrivableArea* road);
    // Not copyable or movable: the selection checks point into the cycle (fates_, slots_).
    PlanningCycle(const PlanningCycle&) = delete;
    PlanningCycle& operator=(const PlanningCycle&) = delete;

    [[nodiscard]] CycleResult plan(const CycleRequest& request, const prediction::Occupancy& world);

    /// Where the rungs are logged (debug); null: spdlog's default logger. Not owned.
    void set_logger(spdlog::logger* logger) { logger_ = logger; }

    /// See SelectionChecks::reaches_goal and goal_near (the loop sets them once per problem).
    void set_goal_test(std::function<bool(int, double, double, double, double)> test,
                       std::function<bool(int, int, Vec2, double)> near = {}) {
        checks_.reaches_goal = std::move(test);
        checks_.goal_near = std::move(near);
    }
    /// SelectionChecks::exhaustive: the reference search instead of the lazy one (tests).
    void set_exhaustive_selection(bool on) { checks_.exhaustive = on; }

    /// The evaluator of the last rung tried (for drawing the candidate bundle).
    [[nodiscard]] const Evaluator& evaluator() const { return *last_; }
    [[nodiscard]] const SelectionChecks& checks() const { return checks_; }
    /// What the last selection made of each of evaluator()'s candidates (what render draws).
    [[nodiscard]] const std::vector<CandidateFate>& fates() const { return fates_; }
    [[nodiscard]] const curvilinear::CurvilinearFrame& frame() const { return frame_; }
    /// The Frenet start of the last cycle (valid when start_in_frame).
    [[nodiscard]] const StartState& start() const { return start_; }

  private:
    /// plan() without the work it did.
    [[nodiscard]] CycleResult plan_budgeted(const CycleRequest& request,
                                            const prediction::Occupancy& world);
    /// The cycle budget is spent (noted in the result, so the loop can count such cycles).
    [[nodiscard]] bool budget_spent(CycleResult& out) const;
    /// Projects the ego into the frame (false: it lies outside) and sets the Frenet start.
    bool start_from(const CycleRequest& q, curvilinear::FrenetStateArc& arc);
    /// A choice at `level` misses a goal due within the horizon: denser levels (and then smaller
    /// margins) searched for one that reaches it; `out` becomes that one if found.
    void search_goal(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc, int level,
                     const CycleRequest& q, const prediction::Occupancy& world, CycleResult& out);
    bool try_reduced_margins(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                             const CycleRequest& q, const prediction::Occupancy& world,
                             CycleResult& out);
    bool try_emergency(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                       const CycleRequest& q, const prediction::Occupancy& world, CycleResult& out);
    /// Fills obstacles_ with the world's obstacle centres for the plan's steps.
    void locate_obstacles(const prediction::Occupancy& world, int step);
    /// The collision box: the vehicle grown by `margin` in length and width.
    void set_margin(double margin);
    /// Sampling levels level_min..level_max (goal_only: only goal-reaching candidates); `kind`
    /// names the grid configuration (its evaluations are kept under kind + level).
    bool try_levels(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                    const sampling::SamplingConfig& grid_config, const std::string& kind,
                    int level_min, int level_max, const prediction::Occupancy& world, int step,
                    const std::string& suffix, CycleResult& out, bool goal_only);
    /// Input-space rung: the manoeuvre grid driven with the KS model from the ego's state, judged
    /// like any candidate (tracked path, collision with each margin in turn, road, goal).
    bool try_manoeuvres(const CycleRequest& q, const prediction::Occupancy& world,
                        CycleResult& out);
    /// One evaluation of the cycle, kept for the rungs that repeat it (the smaller margins judge
    /// the same candidates again): its evaluator and the candidates' tracked paths.
    struct Slot {
        std::unique_ptr<Evaluator> evaluator;
        TrackingCache tracked;
        std::uint64_t cycle = 0;  ///< the cycle it was last evaluated in (0: never)
    };
    /// The slot for `key` (a grid's kind and level, the same request within a cycle), made on
    /// first use with the regular or the relaxed steering-rate bounds.
    Slot& slot(const std::string& key, bool relaxed);
    /// How a rung searches: only for candidates reaching the goal; whether the cycle budget may
    /// cut its search short (not the first level, which every cycle searches in full, nor the
    /// emergency stop, the safety net).
    struct RungOptions {
        bool goal_only = false;
        bool budgeted = true;
    };
    /// Whether any path the ego can drive within the horizon may reach the goal (a quick bound;
    /// true when unsure): when not, the goal search has nothing to find.
    [[nodiscard]] bool goal_within_reach(const CycleRequest& q) const;
    bool try_rung(Slot& slot, const EvaluationRequest& req, const prediction::Occupancy& world,
                  int step, std::string name, CycleResult& out, RungOptions options);

    const curvilinear::CurvilinearFrame& frame_;
    VehicleParameters vehicle_;
    sampling::SamplingConfig sampling_;
    LoopConfig loop_;
    costs::CostWeights weights_;
    EvaluatorConfig evaluator_config_;
    VehicleParameters checked_, relaxed_;  ///< the regular and relaxed steering-rate bounds
    bool has_relaxed_ = false;
    std::map<std::string, Slot> slots_;
    std::uint64_t cycle_ = 0;  ///< plan() calls so far
    const Evaluator* last_ = nullptr;
    CycleWork work_;  ///< of the cycle being planned
    spdlog::logger* logger_ = nullptr;
    [[nodiscard]] spdlog::logger& logger() const;
    std::vector<CandidateFate> fates_;  ///< last_'s candidates, as the last selection judged them
    SelectionChecks checks_;
    StartState start_;
    bool obstacle_cost_ = false;              ///< the distance-to-obstacles weight is set
    costs::ObstaclesAlongPlan obstacles_;     ///< this cycle's obstacle centres in the frame
    std::vector<costs::FrenetObstacle> row_;  ///< one step's, while building obstacles_
    ProjectionMemo projections_;              ///< obstacle centres' frame coordinates
    std::vector<Manoeuvre> manoeuvres_;       ///< the input-space rung's grid
    Plan manoeuvre_plan_;                     ///< scratch for the manoeuvre being judged
};

}  // namespace frenetix::planner
