#include <frenetix/common/config.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/plan_config.hpp>

namespace frenetix::planner {

PlanConfig load_plan_config(const std::filesystem::path& planner_file, int threads) {
    PlanConfig c;
    const std::filesystem::path dir = planner_file.parent_path();
    c.setup.planner = load_planner_settings(planner_file);
    if (threads > 0)
        c.setup.planner.evaluator.threads = threads;
    c.setup.route = curvilinear::load_route_settings(dir / "route.yaml");
    c.vehicles = dir / "vehicles";
    c.setup.vehicle = load_vehicle(c.vehicles, c.setup.planner.vehicle_type);
    ConfigNode root = ConfigNode::load_file(dir / "checker.yaml");
    c.tr1 = costs::Tr1Weights::from_config(root.child("tr1"));
    c.checker_road = checks::RoadConfig::from_config(root.child("road"));
    root.finish();
    return c;
}

}  // namespace frenetix::planner
