// Whole receding-horizon runs of the embedded default scenario (89 planning cycles: prediction,
// sampling, evaluation, selection, KS step), on 1 and 2 evaluator threads; time per run / the
// `cycles` counter = mean time per cycle.
#include <benchmark/benchmark.h>

#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/default_scenario.hpp>

namespace {

using namespace frenetix;

void BM_PlanDefaultScenario(benchmark::State& state) {
    const auto s = scenario::make_default_scenario();
    planner::PlannerSetup setup;
    setup.planner = planner::load_planner_settings(FRENETIX_CONFIG_DIR "/planner.yaml");
    setup.planner.evaluator.threads = static_cast<int>(state.range(0));
    setup.route = curvilinear::load_route_settings(FRENETIX_CONFIG_DIR "/route.yaml");
    setup.vehicle = load_vehicle(FRENETIX_CONFIG_DIR "/vehicles", setup.planner.vehicle_type);
    std::size_t cycles = 0;
    for (auto _ : state) {
        const planner::ScenarioRun run = planner::plan_scenario(s, setup);
        cycles += run.problems[0].cycles;
        benchmark::DoNotOptimize(run.solution.problems.size());
    }
    // Cycles per run (89): the time per run divided by it is the time per planning cycle.
    state.counters["cycles"] =
        benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PlanDefaultScenario)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
