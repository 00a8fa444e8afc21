// The headline figure: one full evaluation (polynomials, conversion, feasibility, cost, ranking)
// of N sampled trajectories, in the fixed setup of the issue so it compares with other planners:
// a 300 m arc of radius 500 m sampled every 0.5 m; start s0 = 10, s_dot0 = 10, d0 = 0.5; dt 0.1,
// horizon 3 s; T in linspace(1.1, 3.0, nT), v in linspace(0.1, 20, nv), d in linspace(-3, 3, nd);
// vehicle type 2 (BMW 320i); desired speed 15 m/s.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/evaluator.hpp>

namespace {

using namespace frenetix;

const curvilinear::CurvilinearFrame& arc_frame() {
    static const curvilinear::CurvilinearFrame frame = [] {
        std::vector<Vec2> pts;
        const double r = 500.0, length = 300.0, spacing = 0.5;
        const int n = static_cast<int>(std::lround(length / spacing));
        for (int i = 0; i <= n; ++i) {
            const double phi = length / r * i / n;
            pts.push_back({r * std::sin(phi), r - r * std::cos(phi)});
        }
        return curvilinear::CurvilinearFrame(std::move(pts));
    }();
    return frame;
}

planner::EvaluationRequest request_for(std::int64_t n) {
    int nt = 8, nv = 10, nd = 10;
    if (n == 12716) {
        nt = 11, nv = 34, nd = 34;
    } else if (n == 90000) {
        nt = 25, nv = 60, nd = 60;
    }
    planner::EvaluationRequest r;
    r.start.frenet = {10.0, 10.0, 0.0, 0.5, 0.0, 0.0};
    r.grid.end_times = sampling::linspace(1.1, 3.0, nt);
    r.grid.end_speeds = sampling::linspace(0.1, 20.0, nv);
    r.grid.end_offsets = sampling::linspace(-3.0, 3.0, nd);
    r.desired_speed = 15.0;
    return r;
}

std::unique_ptr<planner::Evaluator> make_evaluator(int threads) {
    planner::EvaluatorConfig cfg;
    cfg.threads = threads;
    cfg.block_size = 64;
    return std::make_unique<planner::Evaluator>(
        arc_frame(), load_vehicle(FRENETIX_CONFIG_DIR "/vehicles", 2), sampling::SamplingConfig{},
        costs::CostWeights{}, cfg);
}

void BM_Evaluate(benchmark::State& state) {
    const auto request = request_for(state.range(0));
    auto evaluator = make_evaluator(static_cast<int>(state.range(1)));
    evaluator->evaluate(request);  // warm-up: the arena is allocated once
    std::size_t feasible = 0;
    for (auto _ : state) {
        feasible = evaluator->evaluate(request).feasible;
        benchmark::ClobberMemory();
    }
    state.counters["trajectories_per_s"] = benchmark::Counter(
        static_cast<double>(request.grid.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["feasible"] = static_cast<double>(feasible);
    state.counters["threads"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_Evaluate)
    ->ArgsProduct({{800, 12716, 90000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Stage_Generate(benchmark::State& state) {
    const auto request = request_for(90000);
    auto evaluator = make_evaluator(static_cast<int>(state.range(0)));
    evaluator->generate(request);  // warm-up: the arena is allocated once
    for (auto _ : state) {
        evaluator->generate(request);
        benchmark::ClobberMemory();
    }
    state.counters["threads"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_Stage_Generate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Stage_ConvertCheckCost(benchmark::State& state) {
    const auto request = request_for(90000);
    auto evaluator = make_evaluator(static_cast<int>(state.range(0)));
    evaluator->generate(request);
    for (auto _ : state) {
        evaluator->evaluate_candidates();
        benchmark::ClobberMemory();
    }
    state.counters["threads"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_Stage_ConvertCheckCost)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Stage_Rank(benchmark::State& state) {
    const auto request = request_for(90000);
    auto evaluator = make_evaluator(static_cast<int>(state.range(0)));
    evaluator->generate(request);
    evaluator->evaluate_candidates();
    for (auto _ : state) {
        evaluator->rank();
        benchmark::ClobberMemory();
    }
    state.counters["threads"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_Stage_Rank)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
