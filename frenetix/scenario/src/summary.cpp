#include <frenetix/scenario/summary.hpp>

namespace frenetix::scenario {

ScenarioSummary summarize(const Scenario& s) {
    ScenarioSummary out;
    out.benchmark_id = s.meta().benchmark_id;
    out.format_version = std::string(to_xml(s.meta().format_version));
    out.dt = s.dt();
    out.lanelets = s.lanelets().size();
    out.dynamic_obstacles = s.count(ObstacleRole::dynamic_obstacle);
    out.static_obstacles = s.count(ObstacleRole::static_obstacle);
    out.planning_problems = s.planning_problems().size();
    return out;
}

}  // namespace frenetix::scenario
