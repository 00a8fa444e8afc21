#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <utility>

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
    for (const double f : cfg.setup.planner.loop.approach_speed_factors) {
        if (best && time_limit_s && left() <= 0.0)
            break;
        PlannerSetup setup = cfg.setup;
        setup.planner.loop.approach_speed_factor = f;
        setup.planner.loop.wall_time_limit_s = left();
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        if (!best || better(j, best->judgement))
            best = Solved{std::move(r), std::move(j), f, "none", {}};
    }
    if (!best)
        throw std::invalid_argument("loop.approach_speed_factors is empty");
    // Second chances, only when nothing so far is valid: the first valid variant is kept.
    for (const auto& variant : cfg.setup.planner.retry.variants(cfg.setup.planner.sampling)) {
        if (best->judgement.verdict.valid() || (time_limit_s && left() <= 0.0))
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
