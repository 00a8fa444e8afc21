#include "check_report.hpp"

#include <sstream>

#include <frenetix/common/config.hpp>

#include "json.hpp"
#include "report.hpp"

namespace frenetix::cli {

CheckerConfig load_checker_config(const std::filesystem::path& file) {
    ConfigNode root = ConfigNode::load_file(file);
    CheckerConfig c;
    c.weights = costs::Tr1Weights::from_config(root.child("tr1"));
    c.road = checks::RoadConfig::from_config(root.child("road"));
    root.finish();
    c.vehicles = file.parent_path() / "vehicles";
    return c;
}

std::string check_json(const planner::Judgement& j) {
    const checks::SolutionVerdict& v = j.verdict;
    auto b = [](bool x) { return x ? "true" : "false"; };
    std::ostringstream os;
    os << "{\"valid\": " << b(v.valid()) << ", \"reasons\": [";
    for (std::size_t i = 0; i < j.reasons.size(); ++i)
        os << (i ? ", " : "") << json_string(j.reasons[i]);
    os << "], \"checks\": {\"all_problems_solved\": " << b(v.all_problems_solved)
       << ", \"initial_state\": " << b(v.initial_state)
       << ", \"goal_reached\": " << b(v.goal_reached)
       << ", \"collision_free\": " << b(v.collision_free) << ", \"on_road\": " << b(v.on_road)
       << ", \"feasible\": " << b(v.feasible) << "}, \"cost\": " << cost_json(j) << "}";
    return os.str();
}

}  // namespace frenetix::cli
