#include <algorithm>
#include <chrono>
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

}  // namespace

Solved solve(const scenario::Scenario& s, const PlanConfig& cfg,
             std::optional<double> time_limit_s) {
    if (s.planning_problems().empty())
        throw std::invalid_argument(s.origin() + ": the scenario has no planning problem");
    if (time_limit_s && !(*time_limit_s >= 0.0))
        throw std::invalid_argument("the time limit must be a non-negative number of seconds");
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    // Seconds left of the time limit (the configured per-run limit without one).
    auto left = [&] {
        const double configured = cfg.setup.planner.loop.wall_time_limit_s;
        if (!time_limit_s)
            return configured;
        const double used = std::chrono::duration<double>(Clock::now() - started).count();
        return std::min(configured, std::max(0.0, *time_limit_s - used));
    };
    std::optional<Solved> best;
    bool doomed = false;
    for (const double f : cfg.setup.planner.loop.approach_speed_factors) {
        if (best && ((time_limit_s && left() <= 0.0) || doomed))
            break;
        PlannerSetup setup = cfg.setup;
        setup.planner.loop.approach_speed_factor = f;
        setup.planner.loop.wall_time_limit_s = left();
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        if (!best) {
            doomed = !j.verdict.valid() && doomed_from_start(s, r.solution, cfg);
            best = Solved{std::move(r), std::move(j), f, "none", {}};
        } else if (better(j, best->judgement)) {
            best = Solved{std::move(r), std::move(j), f, "none", {}};
        }
    }
    if (!best)
        throw InternalError("loop.approach_speed_factors is empty (the loader refuses that)");
    // Second chances, only when nothing so far is valid: the first valid variant is kept.
    for (const auto& variant : cfg.setup.planner.retry.variants(cfg.setup.planner.sampling)) {
        if (best->judgement.verdict.valid() || doomed || (time_limit_s && left() <= 0.0))
            break;
        PlannerSetup setup = cfg.setup;
        setup.planner.loop.wall_time_limit_s = left();
        setup.planner.sampling = variant.sampling;
        setup.planner.loop.initial_steering_from_reference =
            variant.initial_steering_from_reference;
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        if (j.verdict.valid()) {
            best = Solved{std::move(r),
                          std::move(j),
                          setup.planner.loop.approach_speed_factor,
                          variant.name,
                          {}};
        }
    }
    best->warnings = s.warnings();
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
