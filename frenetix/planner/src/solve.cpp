#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/internal_error.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/xml_reader.hpp>

namespace frenetix::planner {

namespace {

/// What a run's result is ranked by: its judgement and how many steps it planned (the most of
/// any planning problem).
struct Outcome {
    const Judgement& judgement;
    std::size_t steps;
};

/// Valid beats invalid; among valid ones a computed lower TR1 wins; among invalid ones a
/// collision-free run that planned at least as far beats one that collides (both fail, but a plan
/// that misses its goal is of use where one that crashes is not; a goal-dash run that found no
/// dash plans no step and so avoids every collision trivially).
bool better(const Outcome& candidate, const Outcome& best) {
    const checks::SolutionVerdict& c = candidate.judgement.verdict;
    const checks::SolutionVerdict& b = best.judgement.verdict;
    if (c.valid() != b.valid())
        return c.valid();
    if (!c.valid())
        return c.collision_free && !b.collision_free && candidate.steps >= best.steps;
    return candidate.judgement.cost_computed &&
           (!best.judgement.cost_computed ||
            candidate.judgement.cost.total < best.judgement.cost.total);
}

/// Whether no run can give a valid solution: some problem's first state (the initial state,
/// which every solution starts from) already collides or leaves the road. Then further runs only
/// cost time (the first run's solution is reported in any case).
bool doomed_from_start(const scenario::Scenario& s, const scenario::Solution& sol,
                       const PlanConfig& cfg) {
    scenario::Solution first = sol;
    for (auto& pp : first.problems) {
        if (pp.states.size() > 1)
            pp.states.resize(1);
    }
    const checks::SolutionVerdict v =
        checks::check_solution(s, first, cfg.vehicles, cfg.checker_road);
    return !v.collision_free || !v.on_road;
}

/// The run's loop.longitudinal_jerk_factors entry (set as the factor's only entry).
double jerk_factor(const PlannerSetup& setup) {
    return setup.planner.loop.longitudinal_jerk_factors.front();
}

/// The run's route as `plan` reports it: the continuation, and ", corner line" when its
/// reference takes the optimised line through tight corners.
std::string route_name(const PlannerSetup& setup) {
    std::string name(curvilinear::to_string(setup.route.route.continuation));
    if (setup.route.reference_path.corner_line)
        name += ", corner line";
    return name;
}

/// The record of one run made by solve().
RunRecord record_of(const ScenarioRun& r, const Judgement& j, const PlannerSetup& setup,
                    std::string retry, double seconds) {
    RunRecord rec{setup.planner.loop.approach_speed_factor,
                  std::move(retry),
                  route_name(setup),
                  jerk_factor(setup),
                  run_status(r, j),
                  std::nullopt,
                  0,
                  seconds};
    if (j.verdict.valid() && j.cost_computed)
        rec.tr1 = j.cost.total;
    for (const auto& p : r.problems)
        rec.steps = std::max(rec.steps, p.states.empty() ? 0 : p.states.size() - 1);
    return rec;
}

std::vector<curvilinear::RouteSettings> distinct_centre_routes(const scenario::Scenario& s,
                                                               const PlannerSetup& shared);

/// The same route settings with the lane centre lines as the reference (no corner line).
curvilinear::RouteSettings centre_lines(curvilinear::RouteSettings settings) {
    settings.reference_path.corner_line = false;
    return settings;
}

/// The route settings of each continuation whose routes differ from every earlier one's for
/// some planning problem (the first always): a goal with a position has one route whatever the
/// continuation, and an equal route would only plan the same run again. All on the centre lines;
/// then, where the route config has a corner line (reference_path.line_optimiser), each
/// continuation again on it when it moves some problem's reference: a run more per tight-corner
/// route, and as every run's valid solution competes on TR1, no scenario's result gets worse.
std::vector<curvilinear::RouteSettings> distinct_continuations(const scenario::Scenario& s,
                                                               const PlannerSetup& shared) {
    std::vector<curvilinear::RouteSettings> out = distinct_centre_routes(s, shared);
    if (shared.route.reference_path.line.trigger_curvature <= 0.0)
        return out;
    const std::size_t centre = out.size();
    for (std::size_t i = 0; i < centre; ++i) {
        curvilinear::RouteSettings line = out[i];
        line.reference_path.corner_line = true;
        const bool moved = std::any_of(
            s.planning_problems().begin(), s.planning_problems().end(), [&](const auto& p) {
                return shared.cache->route(s, p, line)->line.max_offset_m > 0.0;
            });
        if (moved)
            out.push_back(std::move(line));
    }
    return out;
}

std::vector<curvilinear::RouteSettings> distinct_centre_routes(const scenario::Scenario& s,
                                                               const PlannerSetup& shared) {
    std::vector<curvilinear::RouteSettings> out;
    for (const curvilinear::Continuation c : shared.route.route.continuations) {
        curvilinear::RouteSettings settings = centre_lines(shared.route);
        settings.route.continuation = c;
        const bool repeats = std::any_of(out.begin(), out.end(), [&](const auto& earlier) {
            return std::all_of(s.planning_problems().begin(), s.planning_problems().end(),
                               [&](const auto& p) {
                                   return shared.cache->route(s, p, earlier)->route.lanelets ==
                                          shared.cache->route(s, p, settings)->route.lanelets;
                               });
        });
        if (!repeats)
            out.push_back(std::move(settings));
    }
    return out;
}

}  // namespace

std::string run_status(const ScenarioRun& run, const Judgement& j) {
    for (const auto& p : run.problems) {
        if (p.status != RunStatus::goal_reached)
            return std::string(to_string(p.status));
    }
    return verdict_status(j);
}

namespace {

Solved kept(ScenarioRun&& r, Judgement&& j, const PlannerSetup& setup, std::string retry) {
    return Solved{std::move(r),
                  std::move(j),
                  setup.planner.loop.approach_speed_factor,
                  std::move(retry),
                  route_name(setup),
                  jerk_factor(setup),
                  {},
                  {}};
}

/// solve()'s runs of one scenario: the time they may take, the record of each, the best so far.
class Runs {
  public:
    Runs(const scenario::Scenario& s, const PlanConfig& cfg, std::optional<double> time_limit_s)
        : s_(s),
          cfg_(cfg),
          limit_(time_limit_s),
          clock_(or_steady(cfg.setup.clock)),
          started_(clock_()) {
        // Every run plans the same routes on the same road: built once.
        shared_ = cfg.setup;
        shared_.cache = std::make_shared<RunCache>();
    }

    [[nodiscard]] const PlannerSetup& shared() const { return shared_; }
    [[nodiscard]] bool valid() const { return best_ && best_->judgement.verdict.valid(); }
    [[nodiscard]] bool collides() const {
        return best_ && !best_->judgement.verdict.collision_free;
    }
    /// No further run is worth making: the first could never be valid, or the time is up.
    [[nodiscard]] bool over() { return best_ && (doomed_ || out_of_time()); }

    /// Plans with `setup` (given the time left) and keeps the result when `keep` says so of its
    /// judgement against the best so far (always the first).
    template <class Keep>
    void run(PlannerSetup setup, const std::string& retry, Keep keep) {
        setup.planner.loop.wall_time_limit_s = left();
        const double run_started = clock_();
        ScenarioRun r = plan_scenario(s_, setup);
        Judgement j = judge(s_, r.solution, cfg_.vehicles, cfg_.checker_road, cfg_.tr1);
        runs_.push_back(record_of(r, j, setup, retry, clock_() - run_started));
        const std::size_t steps = runs_.back().steps;
        if (!best_) {
            doomed_ = !j.verdict.valid() && doomed_from_start(s_, r.solution, cfg_);
            best_ = kept(std::move(r), std::move(j), setup, retry);
            best_steps_ = steps;
        } else if (keep(Outcome{j, steps}, Outcome{best_->judgement, best_steps_})) {
            best_ = kept(std::move(r), std::move(j), setup, retry);
            best_steps_ = steps;
        }
    }

    Solved finish() {
        if (!best_)
            throw InternalError("loop.approach_speed_factors is empty (the loader refuses that)");
        best_->warnings = s_.warnings();
        best_->time_limit_hit = skipped_;
        for (const RunRecord& r : runs_)
            best_->time_limit_hit = best_->time_limit_hit || r.status == "time_limit";
        best_->runs = std::move(runs_);
        return std::move(*best_);
    }

  private:
    /// Seconds left of the time limit (the configured per-run limit without one).
    double left() const {
        const double configured = cfg_.setup.planner.loop.wall_time_limit_s;
        if (!limit_)
            return configured;
        return std::min(configured, std::max(0.0, *limit_ - (clock_() - started_)));
    }
    bool out_of_time() { return skipped_ = skipped_ || (limit_ && left() <= 0.0); }

    const scenario::Scenario& s_;
    const PlanConfig& cfg_;
    std::optional<double> limit_;
    SecondsClock clock_;
    double started_;
    PlannerSetup shared_;
    std::optional<Solved> best_;
    std::size_t best_steps_ = 0;  // the steps of best_'s run
    std::vector<RunRecord> runs_;
    bool doomed_ = false;
    /// A run the time limit left out: the result is not what the machine-independent search
    /// gives.
    bool skipped_ = false;
};

}  // namespace

Solved solve(const scenario::Scenario& s, const PlanConfig& cfg,
             std::optional<double> time_limit_s) {
    if (s.planning_problems().empty())
        throw std::invalid_argument(s.origin() + ": the scenario has no planning problem");
    if (time_limit_s && !(*time_limit_s >= 0.0))
        throw std::invalid_argument("the time limit must be a non-negative number of seconds");
    Runs runs(s, cfg, time_limit_s);
    const LoopConfig& loop = cfg.setup.planner.loop;
    for (const curvilinear::RouteSettings& route : distinct_continuations(s, runs.shared())) {
        for (const double jerk : loop.longitudinal_jerk_factors) {
            for (const double f : loop.approach_speed_factors) {
                if (runs.over())
                    break;
                PlannerSetup setup = runs.shared();
                setup.route = route;
                setup.planner.costs.longitudinal_jerk *= jerk;
                setup.planner.loop.longitudinal_jerk_factors = {jerk};
                setup.planner.loop.approach_speed_factor = f;
                setup.planner.loop.initial_steering_from_reference = loop.steered(f);
                runs.run(std::move(setup), "none", better);
            }
        }
    }
    // Second chances, only when nothing so far is valid: the first valid variant is kept (or the
    // first collision-free one, when the best so far collides).
    for (const auto& variant :
         cfg.setup.planner.retry.variants(cfg.setup.planner.sampling, loop.goal_search_level_max,
                                          loop.steered(loop.approach_speed_factors.front()))) {
        if (runs.valid() || runs.over())
            break;
        if (variant.end_hold && !runs.collides())
            continue;  // the yield run is for a collision only
        PlannerSetup setup = runs.shared();
        setup.route = centre_lines(setup.route);
        // As the regular run: the first jerk factor, the first continuation.
        setup.planner.costs.longitudinal_jerk *= loop.longitudinal_jerk_factors.front();
        setup.planner.loop.longitudinal_jerk_factors = {loop.longitudinal_jerk_factors.front()};
        setup.planner.sampling = variant.sampling;
        setup.planner.loop.initial_steering_from_reference =
            variant.initial_steering_from_reference;
        setup.planner.loop.goal_search_level_max =
            variant.goal_search_level_max.value_or(loop.goal_search_level_max);
        if (variant.approach_speed_factor)
            setup.planner.loop.approach_speed_factor = *variant.approach_speed_factor;
        if (variant.goal_dash)
            setup.planner.loop.goal_dash = *variant.goal_dash;
        setup.planner.loop.end_hold = variant.end_hold;
        runs.run(std::move(setup), variant.name, better);
    }
    return runs.finish();
}

Solved solve_file(const std::filesystem::path& scenario_file, const PlanConfig& cfg,
                  std::optional<double> time_limit_s) {
    return solve(scenario::read_scenario(scenario_file), cfg, time_limit_s);
}

Solved solve_xml(std::string_view xml, const PlanConfig& cfg, const std::string& origin,
                 std::optional<double> time_limit_s) {
    return solve(scenario::read_scenario_from_string(xml, origin), cfg, time_limit_s);
}

}  // namespace frenetix::planner
