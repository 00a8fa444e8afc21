#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/work.hpp>
#include <frenetix/prediction/occupancy.hpp>

namespace frenetix::planner {

/// What selection made of one evaluated candidate.
enum class CandidateFate : std::uint8_t {
    infeasible,  ///< failed the evaluator's kinematic checks
    unchecked,   ///< feasible, but the search ended before it
    colliding,   ///< checked: hits an obstacle
    off_road,    ///< checked: collision-free, but leaves the road
    valid,       ///< checked and passed: the choice
};

struct Selection {
    std::optional<std::size_t> candidate;  ///< the chosen candidate index, if any
    std::size_t rank = 0;                  ///< its position in the ranking
    std::size_t checked = 0;               ///< candidates collision-checked
    std::size_t colliding = 0;             ///< of those, how many collided
    std::size_t off_road = 0;              ///< of those, how many left the road (collision-free)
    bool reaches_goal = false;             ///< the candidate reaches the goal within the horizon
    /// With SelectionChecks::hold_steps: the candidate's end passed the hold (false: none that
    /// passed did, and the cheapest that passed is the choice).
    bool end_held = false;
    std::size_t unheld = 0;  ///< passing candidates whose end failed the hold
    /// SelectionChecks::work_limit was reached before every candidate was judged: the choice (if
    /// any) is the cheapest valid one among those judged, in cost order before the first left
    /// unjudged.
    bool cut_short = false;
    /// The work of every candidate judged (whole batches, the winner's included), for the budget.
    CycleWork work;
};

/// The tracked paths of one evaluation's candidates, as far as a search simulated them: the
/// fallback ladder re-checks the same candidates with smaller margins, and the simulation is most
/// of a search's time. Valid for one evaluation and one start state; reset() when either changes.
/// Each candidate is touched by one task at a time (a batch's candidates are distinct).
class TrackingCache {
  public:
    /// Returns the states by which it grew its arrays (0 when they were large enough).
    std::size_t reset(std::size_t candidates, std::size_t steps);
    [[nodiscard]] std::size_t steps() const { return steps_; }
    [[nodiscard]] std::size_t candidates() const { return done_.size(); }
    /// Steps of candidate c simulated so far, and its arrays (steps() values each).
    [[nodiscard]] std::size_t& done(std::size_t c) { return done_[c]; }
    [[nodiscard]] KsState& state(std::size_t c) { return state_[c]; }
    [[nodiscard]] double* x(std::size_t c) { return x_.data() + c * steps_; }
    [[nodiscard]] double* y(std::size_t c) { return y_.data() + c * steps_; }
    [[nodiscard]] double* psi(std::size_t c) { return psi_.data() + c * steps_; }
    [[nodiscard]] double* v(std::size_t c) { return v_.data() + c * steps_; }

    /// What the searches learnt of candidate c's tracked path that a smaller margin does not
    /// change, so that the ladder's later searches skip it: the index of its first goal state
    /// (kGoalUnknown until a goal pass judged it, kNoGoal when it has none), ...
    static constexpr std::int32_t kGoalUnknown = -2;
    static constexpr std::int32_t kNoGoal = -1;
    [[nodiscard]] std::int32_t& goal(std::size_t c) { return memo_[c].goal; }
    /// ... how many leading states are known on the road, and the first off it (-1: none known),
    [[nodiscard]] std::uint32_t& road_ok(std::size_t c) { return memo_[c].road_ok; }
    [[nodiscard]] std::int32_t& road_off(std::size_t c) { return memo_[c].road_off; }
    /// ... and how many leading states are known collision-free with the collision box of
    /// use_box() (and so with any box inside it).
    [[nodiscard]] std::uint32_t& clear(std::size_t c) { return memo_[c].clear; }
    /// Before a search with collision box `ego`: what is known collision-free stays known when
    /// `ego` fits inside the box it was found with (a smaller margin), else it is forgotten.
    void use_box(const checks::EgoFootprint& ego);

  private:
    struct Memo {
        std::int32_t goal = kGoalUnknown;
        std::uint32_t road_ok = 0;
        std::int32_t road_off = -1;
        std::uint32_t clear = 0;
    };
    std::size_t steps_ = 0;
    std::vector<std::size_t> done_;
    std::vector<KsState> state_;
    std::vector<Memo> memo_;
    checks::EgoFootprint clear_box_{};     // the box the clear() counts hold for
    std::vector<double> x_, y_, psi_, v_;  // candidate x step, grown on demand, never shrunk
};

/// What a candidate must also pass after the kinematic checks.
struct SelectionChecks {
    checks::EgoFootprint ego;                    ///< box for the collision check
    const checks::DrivableArea* road = nullptr;  ///< road compliance when set
    checks::EgoFootprint road_box;               ///< box that must stay on the road
    /// Candidates in the first parallel batch (batches then double up to 64 times it). The same
    /// for any thread count, so that the work counted before each batch is too.
    std::size_t batch = 64;
    /// Whether a state (absolute step, position, heading, speed of the planned point) reaches the
    /// goal. When set, a candidate is checked only up to its first such state: the solution ends
    /// there, so what would follow (e.g. the end of the road just past the goal) does not count.
    std::function<bool(int step, double x, double y, double theta, double v)> reaches_goal;
    /// Optional, with reaches_goal: false only when no state at an absolute step in [first, last]
    /// whose planned point lies within `reach` of `from` reaches the goal (a quick bound, true
    /// when unsure). The goal pass then skips candidates that cannot get near the goal.
    std::function<bool(int first, int last, Vec2 from, double reach)> goal_near;
    /// When set, a candidate is judged by the path the KS-driven ego drives when it tracks the
    /// candidate from `start` (simulate_tracking), not by the candidate itself: the two differ
    /// where the candidate asks for more steering rate than the vehicle has.
    const VehicleParameters* tracking = nullptr;
    KsState start{};
    double dt = 0.1;
    /// Only candidates that reach the goal count (reaches_goal must be set).
    bool goal_only = false;
    /// When set (with tracking), tracked paths are kept here and reused by the next search over
    /// the same evaluation; it must have been reset for it.
    TrackingCache* cache = nullptr;
    /// When set, receives every evaluated candidate's fate (indexed by candidate).
    std::vector<CandidateFate>* fates = nullptr;
    /// When set, the search starts no further batch once the work of the candidates it judged
    /// (work_units of Selection::work) reaches this (the cycle budget's rest): it returns what the
    /// candidates judged before the first unjudged one (in cost order) gave. Batches are judged
    /// whole and their sizes do not depend on the thread count, so where a search is cut does not
    /// depend on the machine, its load or the threads.
    std::optional<std::uint64_t> work_limit;
    /// The reference search, for tests: the goal test on every feasible candidate first, then the
    /// checks in cost order. The lazy search (false) gives the same result with less work.
    bool exhaustive = false;
    /// The end hold (EndHold; 0 steps: none): outside the goal pass (a plan that reaches the goal
    /// ends there), the first passing candidate in cost order whose last tracked state, braked
    /// straight ahead at hold_deceleration (m/s^2) to a stop and then standing, is collision-free
    /// for hold_steps steps after the path's end is chosen; the first passing one when none is.
    std::size_t hold_steps = 0;
    double hold_deceleration = 0.0;
};

/// Walks the feasible candidates in cost order, checking them in parallel batches (in the
/// evaluator's task arena, so with at most its threads) for collisions and (when a drivable area is
/// given) road compliance, and returns the cheapest candidate passing both. Within a batch the
/// lowest rank wins, so the choice is the same for any thread count. The trajectory's first point
/// is at absolute time step `first_step`.
[[nodiscard]] Selection select_collision_free(const Evaluator& evaluator,
                                              const prediction::Occupancy& world, int first_step,
                                              const SelectionChecks& checks);

/// Whether every box of the trajectory (position shifted by the footprint's centre offset) lies
/// on the road.
[[nodiscard]] bool stays_on_road(const checks::DrivableArea& road, std::span<const double> x,
                                 std::span<const double> y, std::span<const double> theta,
                                 const checks::EgoFootprint& box);

}  // namespace frenetix::planner
