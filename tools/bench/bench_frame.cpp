// Curvilinear frame: projection of 1e5 points, and 90,000 x 30 Frenet states -> Cartesian on 1
// and 2 threads (the evaluator's batch shape: structure of arrays, one block per task).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <frenetix/curvilinear/frenet_state.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/scenario/default_scenario.hpp>

namespace {

using namespace frenetix;
using namespace frenetix::curvilinear;

const CurvilinearFrame& default_frame() {
    static const CurvilinearFrame frame = [] {
        const auto s = scenario::make_default_scenario();
        auto r = analyze_route(s, s.planning_problems()[0], RouteConfig{}, ReferencePathConfig{},
                               FrameConfig{});
        return std::move(*r.frame);
    }();
    return frame;
}

void BM_ProjectPoints(benchmark::State& state) {
    const CurvilinearFrame& f = default_frame();
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> us(0.0, f.length()), ud(-6.0, 6.0);
    std::vector<double> x(n), y(n), s(n), d(n);
    std::vector<FrameStatus> st(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 p{};
        while (f.to_cartesian(us(rng), ud(rng), p) != FrameStatus::ok) {
        }
        x[i] = p.x;
        y[i] = p.y;
    }
    for (auto _ : state) {
        f.to_frenet(x, y, s, d, st);
        benchmark::DoNotOptimize(s.data());
    }
    state.counters["points_per_s"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["vertices"] = static_cast<double>(f.size());
}
BENCHMARK(BM_ProjectPoints)->Arg(100000)->Unit(benchmark::kMillisecond);

/// Frenet states of `candidates` trajectories with `steps` points each, channel-major.
struct FrenetBatch {
    std::size_t count;
    std::vector<double> s, s_dot, s_ddot, d, d_prime, d_pprime;
    std::vector<double> x, y, theta, v, a, kappa;
    std::vector<StateStatus> status;
};

FrenetBatch make_batch(const CurvilinearFrame& f, std::size_t candidates, std::size_t steps) {
    FrenetBatch b;
    b.count = candidates * steps;
    for (auto* v : {&b.s, &b.s_dot, &b.s_ddot, &b.d, &b.d_prime, &b.d_pprime, &b.x, &b.y, &b.theta,
                    &b.v, &b.a, &b.kappa}) {
        v->resize(b.count);
    }
    b.status.resize(b.count);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> v0(5.0, 20.0), d1(-3.0, 3.0);
    for (std::size_t c = 0; c < candidates; ++c) {
        const double speed = v0(rng), offset = d1(rng);
        for (std::size_t k = 0; k < steps; ++k) {
            const double t = 0.1 * static_cast<double>(k);
            const std::size_t i = c * steps + k;
            b.s[i] = 40.0 + speed * t;
            b.s_dot[i] = speed;
            b.s_ddot[i] = 0.2;
            b.d[i] = -1.75 + offset * t / 3.0;
            b.d_prime[i] = offset / 3.0 / speed;
            b.d_pprime[i] = 0.0;
        }
    }
    (void)f;
    return b;
}

void convert_range(const CurvilinearFrame& f, FrenetBatch& b, std::size_t lo, std::size_t hi) {
    const FrenetArrays in{b.s, b.s_dot, b.s_ddot, b.d, b.d_prime, b.d_pprime};
    const CartesianArrays out{b.x, b.y, b.theta, b.v, b.a, b.kappa, b.status};
    frenet_to_cartesian(f, in, out, lo, hi);
}

void BM_FrenetToCartesian(benchmark::State& state) {
    const CurvilinearFrame& f = default_frame();
    const auto candidates = static_cast<std::size_t>(state.range(0));
    const int threads = static_cast<int>(state.range(1));
    constexpr std::size_t kSteps = 30;
    FrenetBatch b = make_batch(f, candidates, kSteps);
    tbb::task_arena arena(threads);
    for (auto _ : state) {
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, b.count, 4096),
                              [&](const tbb::blocked_range<std::size_t>& r) {
                                  convert_range(f, b, r.begin(), r.end());
                              });
        });
        benchmark::DoNotOptimize(b.x.data());
    }
    state.counters["states_per_s"] = benchmark::Counter(
        static_cast<double>(b.count), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["threads"] = threads;
}
BENCHMARK(BM_FrenetToCartesian)
    ->Args({90000, 1})
    ->Args({90000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
