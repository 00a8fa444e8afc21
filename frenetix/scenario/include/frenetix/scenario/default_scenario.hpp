#pragma once

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::scenario {

/// Benchmark ID of the embedded scenario.
inline constexpr const char* kDefaultScenarioId = "ZAM_FrenetixDemo-1_1_T-1";

/// The project's own small 2020a scenario, generated in code so the demo needs no files: a two-lane
/// road (straight, a 150 m-radius left curve, straight; 3.5 m lanes, 80 km/h sign), three cars
/// with ground-truth trajectories over 10 s, one parked car, and a goal region across both lanes
/// 155 m ahead of the ego that can only be reached in time by overtaking the slow car ahead.
[[nodiscard]] Scenario make_default_scenario();

}  // namespace frenetix::scenario
