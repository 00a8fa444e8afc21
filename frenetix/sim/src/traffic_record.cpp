#include <cmath>
#include <stdexcept>

#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/sim/traffic_record.hpp>

namespace frenetix::sim {

namespace {

scenario::ObstacleType type_of(const std::string& vclass) {
    using scenario::ObstacleType;
    if (vclass == "truck" || vclass == "trailer" || vclass == "delivery")
        return ObstacleType::truck;
    if (vclass == "bus" || vclass == "coach")
        return ObstacleType::bus;
    if (vclass == "bicycle")
        return ObstacleType::bicycle;
    if (vclass == "pedestrian")
        return ObstacleType::pedestrian;
    if (vclass == "motorcycle" || vclass == "moped")
        return ObstacleType::motorcycle;
    return ObstacleType::car;
}

scenario::State state_of(const VehicleState& v, int step) {
    return scenario::exact_state(v.center, v.theta, v.v, step);
}

}  // namespace

scenario::Obstacle traffic_obstacle(const VehicleState& v, int id, int step) {
    return scenario::rectangle_obstacle(id, scenario::ObstacleRole::dynamic_obstacle,
                                        type_of(v.vehicle_class), v.length, v.width,
                                        {state_of(v, step)});
}

void require_plausible(const std::vector<VehicleState>& vehicles) {
    constexpr double kFar = 1e7, kBig = 1000.0;
    for (const auto& v : vehicles) {
        // Written as "within", so that NaN fails every test.
        const bool ok = std::abs(v.center.x) <= kFar && std::abs(v.center.y) <= kFar &&
                        std::abs(v.theta) <= kFar && std::abs(v.v) <= kBig && v.length > 0.0 &&
                        v.length <= kBig && v.width > 0.0 && v.width <= kBig;
        if (!ok) {
            throw SimulationError("the simulator reported an impossible state for vehicle '" +
                                  v.id +
                                  "' (position, heading, speed or size NaN, infinite or "
                                  "out of range)");
        }
    }
}

int TrafficRecorder::id_of(const std::string& vehicle) const {
    const auto it = open_.find(vehicle);
    if (it == open_.end())
        throw std::logic_error("traffic recorder: vehicle '" + vehicle + "' was never recorded");
    return obstacles_[it->second].id;
}

void TrafficRecorder::record(int step, const std::vector<VehicleState>& vehicles) {
    for (const auto& v : vehicles) {
        auto it = open_.find(v.id);
        if (it != open_.end() && last_step_[it->second] == step - 1) {
            obstacles_[it->second].trajectory.push_back(state_of(v, step));
            last_step_[it->second] = step;
            continue;
        }
        scenario::Obstacle o = traffic_obstacle(v, next_id_++, step);
        open_[v.id] = obstacles_.size();
        last_step_.push_back(step);
        obstacles_.push_back(std::move(o));
    }
}

}  // namespace frenetix::sim
