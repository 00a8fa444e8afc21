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

Solved solve(const scenario::Scenario& s, const PlanConfig& cfg) {
    if (s.planning_problems().empty())
        throw std::invalid_argument(s.origin() + ": the scenario has no planning problem");
    std::optional<Solved> best;
    for (const double f : cfg.setup.planner.loop.approach_speed_factors) {
        PlannerSetup setup = cfg.setup;
        setup.planner.loop.approach_speed_factor = f;
        ScenarioRun r = plan_scenario(s, setup);
        Judgement j = judge(s, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
        if (!best || better(j, best->judgement))
            best = Solved{std::move(r), std::move(j), f, "none", {}};
    }
    if (!best)
        throw std::invalid_argument("loop.approach_speed_factors is empty");
    // Second chances, only when nothing so far is valid: the first valid variant is kept.
    for (const auto& variant : cfg.setup.planner.retry.variants(cfg.setup.planner.sampling)) {
        if (best->judgement.verdict.valid())
            break;
        PlannerSetup setup = cfg.setup;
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

Solved solve_file(const std::filesystem::path& scenario_file, const PlanConfig& cfg) {
    return solve(scenario::read_scenario(scenario_file), cfg);
}

Solved solve_xml(std::string_view xml, const PlanConfig& cfg, const std::string& origin) {
    return solve(scenario::read_scenario_from_string(xml, origin), cfg);
}

}  // namespace frenetix::planner
