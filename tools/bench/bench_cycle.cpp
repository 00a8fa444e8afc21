// Real planning cycles of corpus runs, replayed: the scenario is planned up to the cycle's step
// (not timed), then that cycle's plan() runs as the timed loop: every rung the ladder tries
// (evaluation, lazy selection with tracking simulation, collision and road checks). Three kinds
// of cycle: dense urban traffic, a lane change in traffic, slowing down in a jam. The cycle
// budget is off, so the figure is the whole work a cycle needs.
#include <memory>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <frenetix/corpus/manifest.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/xml_reader.hpp>

namespace {

using namespace frenetix;

struct CycleCase {
    const char* benchmark_id;
    int step;
};

void plan_cycle(benchmark::State& state, CycleCase c) {
    const auto dir = corpus::find_corpus(FRENETIX_DEFAULT_SCENARIO_DIR);
    if (!dir) {
        state.SkipWithError("scenario corpus not found (set FRENETIX_SCENARIOS)");
        return;
    }
    const auto s =
        scenario::read_scenario(*dir / "noninteractive" / (std::string(c.benchmark_id) + ".xml"));
    planner::PlannerSetup setup;
    setup.planner = planner::load_planner_settings(FRENETIX_CONFIG_DIR "/planner.yaml");
    setup.planner.evaluator.threads = static_cast<int>(state.range(0));
    setup.planner.loop.cycle_budget_work = 0;
    setup.route = curvilinear::load_route_settings(FRENETIX_CONFIG_DIR "/route.yaml");
    setup.vehicle = load_vehicle(FRENETIX_CONFIG_DIR "/vehicles", setup.planner.vehicle_type);
    // The fallback ladder logs every cycle it decides; not into the benchmark's output.
    setup.logger =
        std::make_shared<spdlog::logger>("bench", std::make_shared<spdlog::sinks::null_sink_st>());
    bool ran = false;
    std::size_t rungs = 0;
    setup.probe = [&](planner::PlanningCycle& cycle, const planner::CycleRequest& q,
                      const prediction::Occupancy& world) {
        if (ran || q.step < c.step)
            return;
        ran = true;
        for (auto _ : state) {
            const planner::CycleResult r = cycle.plan(q, world);
            rungs = r.rungs.size();
            benchmark::DoNotOptimize(r.plan.x.data());
        }
    };
    const auto stop_after = [&](int, const planner::PlanningCycle&, const planner::CycleResult&) {
        return !ran;
    };
    (void)planner::plan_scenario(s, setup, stop_after);
    if (!ran) {
        state.SkipWithError("the run ended before the cycle's step");
        return;
    }
    state.counters["rungs"] = static_cast<double>(rungs);
    state.counters["threads"] = static_cast<double>(state.range(0));
}

const bool registered = [] {
    for (const CycleCase c : {CycleCase{"USA_Lanker-2_6_T-1", 10},     // 77 vehicles, urban
                              CycleCase{"C-DEU_B471-1_3_T-1", 16},     // a lane change in traffic
                              CycleCase{"USA_US101-13_2_T-1", 21}}) {  // slowing in a jam
        const std::string name =
            std::string("BM_PlanCycle/") + c.benchmark_id + "@" + std::to_string(c.step);
        benchmark::RegisterBenchmark(name.c_str(), plan_cycle, c)
            ->Arg(1)
            ->Arg(2)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    return true;
}();

}  // namespace
