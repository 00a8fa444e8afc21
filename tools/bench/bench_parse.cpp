// Scenario parsing: the largest corpus file from disk, and the embedded scenario from memory.
#include <algorithm>
#include <filesystem>

#include <benchmark/benchmark.h>

#include <frenetix/corpus/manifest.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

namespace {

namespace fs = std::filesystem;
using namespace frenetix::scenario;

void BM_ParseLargestCorpusFile(benchmark::State& state) {
    const auto dir = frenetix::corpus::find_corpus(FRENETIX_DEFAULT_SCENARIO_DIR);
    if (!dir) {
        state.SkipWithError("scenario corpus not found (set FRENETIX_SCENARIOS)");
        return;
    }
    fs::path largest;
    std::uintmax_t size = 0;
    for (const auto& row : frenetix::corpus::read_manifest(*dir / "MANIFEST.tsv")) {
        const fs::path f = row.scenario_file(*dir);
        if (fs::file_size(f) > size) {
            size = fs::file_size(f);
            largest = f;
        }
    }
    state.SetLabel(largest.filename().string() + " (" + std::to_string(size) + " bytes)");
    for (auto _ : state) {
        Scenario s = read_scenario(largest);
        benchmark::DoNotOptimize(s);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(size));
}
BENCHMARK(BM_ParseLargestCorpusFile)->Unit(benchmark::kMillisecond);

void BM_ParseDefaultScenarioFromMemory(benchmark::State& state) {
    const std::string xml = to_xml_string(make_default_scenario());
    for (auto _ : state) {
        Scenario s = read_scenario_from_string(xml);
        benchmark::DoNotOptimize(s);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                            static_cast<int64_t>(xml.size()));
}
BENCHMARK(BM_ParseDefaultScenarioFromMemory)->Unit(benchmark::kMillisecond);

void BM_WriteDefaultScenario(benchmark::State& state) {
    const Scenario s = make_default_scenario();
    for (auto _ : state) {
        std::string xml = to_xml_string(s);
        benchmark::DoNotOptimize(xml);
    }
}
BENCHMARK(BM_WriteDefaultScenario)->Unit(benchmark::kMillisecond);

}  // namespace
