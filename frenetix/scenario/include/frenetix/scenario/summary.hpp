#pragma once

#include <cstddef>
#include <string>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::scenario {

/// Element counts of a scenario as `frenetix info` reports them. Static and dynamic counts include
/// the 2018b `<obstacle>` form by role; environment and phantom obstacles are counted apart.
struct ScenarioSummary {
    std::string benchmark_id;
    std::string format_version;  ///< as read ("2018b" or "2020a")
    double dt = 0.0;
    std::size_t lanelets = 0;
    std::size_t dynamic_obstacles = 0;
    std::size_t static_obstacles = 0;
    std::size_t planning_problems = 0;
};

[[nodiscard]] ScenarioSummary summarize(const Scenario& s);

}  // namespace frenetix::scenario
