#pragma once
// The fuzzed entry points, one per untrusted input. Each takes the raw bytes and returns 0; the
// input errors the reader or loader is documented to throw (ScenarioError, ConfigError, the
// simulation's SimulationError) are the expected answers to bad bytes and are caught; anything
// else escapes and is a bug (libFuzzer reports it as a crash). The same bodies replay the kept
// regression inputs in the normal test run (fuzz_replay_test.cpp).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace frenetix::fuzz {

int scenario_reader(const std::uint8_t* data, std::size_t size);
int solution_reader(const std::uint8_t* data, std::size_t size);
int planner_config(const std::uint8_t* data, std::size_t size);
int route_config(const std::uint8_t* data, std::size_t size);
int checker_config(const std::uint8_t* data, std::size_t size);
int vehicle_config(const std::uint8_t* data, std::size_t size);
int simulation_config(const std::uint8_t* data, std::size_t size);
int traci_vehicles(const std::uint8_t* data, std::size_t size);

struct Target {
    std::string_view name;
    int (*run)(const std::uint8_t*, std::size_t);
};
/// Every target, by the name of its fuzzer executable (fuzz_<name>) and regression folder.
[[nodiscard]] std::span<const Target> targets();

}  // namespace frenetix::fuzz
