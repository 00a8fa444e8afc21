// Occupancy for the largest corpus scenario, and the collision check of 90,000 candidates x 30
// steps against it on 1 and 2 threads.
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/corpus/manifest.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/xml_reader.hpp>

namespace {

using namespace frenetix;

const scenario::Scenario* largest_scenario() {
    static const std::optional<scenario::Scenario> s = []() -> std::optional<scenario::Scenario> {
        const auto dir = corpus::find_corpus(FRENETIX_DEFAULT_SCENARIO_DIR);
        if (!dir)
            return std::nullopt;
        std::filesystem::path largest;
        std::uintmax_t size = 0;
        for (const auto& row : corpus::read_manifest(*dir / "MANIFEST.tsv")) {
            const auto f = row.scenario_file(*dir);
            if (std::filesystem::file_size(f) > size) {
                size = std::filesystem::file_size(f);
                largest = f;
            }
        }
        return scenario::read_scenario(largest);
    }();
    return s ? &*s : nullptr;
}

void BM_OccupancyBuild(benchmark::State& state) {
    const auto* s = largest_scenario();
    if (!s) {
        state.SkipWithError("scenario corpus not found (set FRENETIX_SCENARIOS)");
        return;
    }
    std::size_t shapes = 0;
    for (auto _ : state) {
        const auto w = prediction::Occupancy::build(*s, 0, 31, prediction::PredictionConfig{});
        shapes = w.shape_count();
        benchmark::DoNotOptimize(shapes);
    }
    state.SetLabel(s->meta().benchmark_id);
    state.counters["obstacles"] = static_cast<double>(s->obstacles().size());
    state.counters["shapes"] = static_cast<double>(shapes);
}
BENCHMARK(BM_OccupancyBuild)->Unit(benchmark::kMillisecond);

void BM_CollisionCheck(benchmark::State& state) {
    const auto* s = largest_scenario();
    if (!s) {
        state.SkipWithError("scenario corpus not found (set FRENETIX_SCENARIOS)");
        return;
    }
    const auto world = prediction::Occupancy::build(*s, 0, 31, prediction::PredictionConfig{});
    // 90,000 straight candidates from the ego start: headings +-0.3 rad around the initial one,
    // speeds 0..20 m/s, 31 states (0 .. 3 s).
    constexpr std::size_t kCandidates = 90000, kSteps = 31;
    const auto& init = s->planning_problems()[0].initial_state;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> dh(-0.3, 0.3), sp(0.0, 20.0);
    std::vector<double> x(kCandidates * kSteps), y(x.size()), th(x.size());
    for (std::size_t c = 0; c < kCandidates; ++c) {
        const double h = init.orientation.value() + dh(rng), v = sp(rng);
        for (std::size_t k = 0; k < kSteps; ++k) {
            const double t = 0.1 * static_cast<double>(k);
            x[c * kSteps + k] = init.position.x + v * t * std::cos(h);
            y[c * kSteps + k] = init.position.y + v * t * std::sin(h);
            th[c * kSteps + k] = h;
        }
    }
    const checks::EgoFootprint ego{4.298, 1.674};
    std::vector<std::uint8_t> hit(kCandidates);
    tbb::task_arena arena(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kCandidates, 256),
                              [&](const tbb::blocked_range<std::size_t>& r) {
                                  for (std::size_t c = r.begin(); c != r.end(); ++c) {
                                      const std::size_t o = c * kSteps;
                                      hit[c] =
                                          checks::first_collision(world, 0, {x.data() + o, kSteps},
                                                                  {y.data() + o, kSteps},
                                                                  {th.data() + o, kSteps}, ego)
                                              .has_value();
                                  }
                              });
        });
        benchmark::ClobberMemory();
    }
    std::size_t colliding = 0;
    for (auto h : hit)
        colliding += h;
    state.counters["colliding"] = static_cast<double>(colliding);
    state.counters["candidates_per_s"] = benchmark::Counter(
        static_cast<double>(kCandidates), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["threads"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_CollisionCheck)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
