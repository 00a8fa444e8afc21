#include <frenetix/planner/settings.hpp>

namespace frenetix::planner {

PlannerSettings load_planner_settings(const std::filesystem::path& file) {
    return planner_settings_from(ConfigNode::load_file(file));
}

PlannerSettings planner_settings_from(ConfigNode root) {
    PlannerSettings s;
    ConfigNode vehicle = root.child("vehicle");
    s.vehicle_type = vehicle.integer("type");
    vehicle.finish();
    s.sampling = sampling::SamplingConfig::from_config(root.child("sampling"));
    s.evaluator = EvaluatorConfig::from_config(root.child("evaluator"));
    s.costs = costs::CostWeights::from_config(root.child("costs"));
    s.loop = LoopConfig::from_config(root.child("loop"));
    s.prediction = prediction::PredictionConfig::from_config(root.child("prediction"));
    s.road = checks::RoadConfig::from_config(root.child("road"));
    s.retry = RetryConfig::from_config(root.child("retry"));
    root.finish();
    return s;
}

}  // namespace frenetix::planner
