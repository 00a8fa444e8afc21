#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/internal_error.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/xml_reader.hpp>

namespace frenetix::planner {

namespace {

/// Valid beats invalid; among valid ones a computed lower TR1 wins.
bool better(const Judgement& candidate, const Judgement& best) {
    if (candidate.verdict.valid() != best.verdict.valid())
        return candidate.verdict.valid();
    return candidate.verdict.valid() && candidate.cost_computed &&
           (!best.cost_computed || candidate.cost.total < best.cost.total);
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

/// The record of one run made by solve().
RunRecord record_of(const ScenarioRun& r, const Judgement& j, double factor, std::string retry,
                    double seconds) {
    RunRecord rec{factor, std::move(retry), run_status(r, j), std::nullopt, 0, seconds};
    if (j.verdict.valid() && j.cost_computed)
        rec.tr1 = j.cost.total;
    for (const auto& p : r.problems)
        rec.steps = std::max(rec.steps, p.states.empty() ? 0 : p.states.size() - 1);
    return rec;
}

}  // namespace

std::string run_status(const ScenarioRun& run, const Judgement& j) {
    for (const auto& p : run.problems) {
        if (p.status != RunStatus::goal_reached)
            return std::string(to_string(p.status));
    }
    return verdict_status(j);
}

Solved solve(const scenario::Scenario& s, const PlanConfig& cfg,
             std::optional<double> time_limit_s) {
    if (s.planning_problems().empty())
        throw std::invalid_argument(s.origin() + ": the scenario has no planning problem");
    if (time_limit_s && !(*time_limit_s >= 0.0))
        throw std::invalid_argument("the time limit must be a non-negative number of seconds");
    const SecondsClock clock = or_steady(cfg.setup.clock);
    const double started = clock();
    // Seconds left of the time limit (the configured per-run limit without one).
    auto left = [&] {
        const double configured = cfg.setup.planner.loop.wall_time_limit_s;
        if (!time_limit_s)
            return configured;
        return std::min(configured, std::max(0.0, *time_limit_s - (clock() - started)));
    };
    // A run the time limit left out: the result is not what the machine-independent search gives.
    bool skipped = false;
    auto out_of_time = [&] { return skipped = skipped || (time_limit_s && left() <= 0.0); };
    std::optional<Solved> best;
    std::vector<RunRecord> runs;
    auto since = [&clock](double t) { return clock() - t; };
    bool doomed = false;
    // Every run plans the same routes on the same road: built once.
    PlannerSetup shared = cfg.setup;
    shared.cache = std::make_shared<RunCache>();
    for (const double f : cfg.setup.planner.loop.approach_speed_factors) {
        if (best && (doomed || out_of_time()))
            break;
        PlannerSetup setup = shared;
        setup.planner.loop.approach_speed_factor = f;
        setup.planner.loop.initial_steering_from_reference = setup.planner.loop.steered(f);
        setup.planner.loop.wall_time_limit_s = left();
        const double run_started = clock();
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        runs.push_back(record_of(r, j, f, "none", since(run_started)));
        if (!best) {
            doomed = !j.verdict.valid() && doomed_from_start(s, r.solution, cfg);
            best = Solved{std::move(r), std::move(j), f, "none", {}, {}};
        } else if (better(j, best->judgement)) {
            best = Solved{std::move(r), std::move(j), f, "none", {}, {}};
        }
    }
    if (!best)
        throw InternalError("loop.approach_speed_factors is empty (the loader refuses that)");
    // Second chances, only when nothing so far is valid: the first valid variant is kept.
    const LoopConfig& loop = cfg.setup.planner.loop;
    for (const auto& variant :
         cfg.setup.planner.retry.variants(cfg.setup.planner.sampling, loop.goal_search_level_max,
                                          loop.steered(loop.approach_speed_factors.front()))) {
        if (best->judgement.verdict.valid() || doomed || out_of_time())
            break;
        PlannerSetup setup = shared;
        setup.planner.loop.wall_time_limit_s = left();
        setup.planner.sampling = variant.sampling;
        setup.planner.loop.initial_steering_from_reference =
            variant.initial_steering_from_reference;
        setup.planner.loop.goal_search_level_max =
            variant.goal_search_level_max.value_or(loop.goal_search_level_max);
        const double run_started = clock();
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        runs.push_back(record_of(r, j, setup.planner.loop.approach_speed_factor, variant.name,
                                 since(run_started)));
        if (j.verdict.valid()) {
            best = Solved{std::move(r), std::move(j), setup.planner.loop.approach_speed_factor,
                          variant.name, {},           {}};
        }
    }
    best->warnings = s.warnings();
    best->time_limit_hit = skipped;
    for (const RunRecord& r : runs)
        best->time_limit_hit = best->time_limit_hit || r.status == "time_limit";
    best->runs = std::move(runs);
    return std::move(*best);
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
