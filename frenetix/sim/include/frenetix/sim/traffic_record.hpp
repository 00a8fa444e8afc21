#pragma once

#include <map>
#include <string>
#include <vector>

#include <frenetix/scenario/obstacle.hpp>
#include <frenetix/sim/traffic_simulator.hpp>

namespace frenetix::sim {

/// A simulator's vehicle as a CommonRoad dynamic obstacle with its state at `step` (type from
/// the SUMO vClass, a rectangle of its length and width).
[[nodiscard]] scenario::Obstacle traffic_obstacle(const VehicleState& v, int id, int step);

/// The simulator's numbers checked before they become obstacles: a position, heading, speed or
/// size that is NaN, infinite or absurd (beyond 1e7 m, a size not in (0, 1000] m, a speed beyond
/// 1000 m/s) throws SimulationError naming the vehicle: never a silent wrong world, and no
/// overflow in the boxes built from them.
void require_plausible(const std::vector<VehicleState>& vehicles);

/// Every vehicle's states as CommonRoad dynamic obstacles, step by step; a vehicle that leaves
/// and comes back gets a new obstacle (trajectories have no gaps).
class TrafficRecorder {
  public:
    explicit TrafficRecorder(int first_id) : next_id_(first_id) {}
    void record(int step, const std::vector<VehicleState>& vehicles);
    [[nodiscard]] const std::vector<scenario::Obstacle>& obstacles() const { return obstacles_; }
    /// The obstacle ID the recording gives SUMO vehicle `vehicle` now (its last recorded stretch):
    /// the planner's world uses it too, so that what the loop reports (a collision with obstacle
    /// N) names the obstacle the simulated scenario has. Throws std::logic_error for a vehicle
    /// never recorded.
    [[nodiscard]] int id_of(const std::string& vehicle) const;

  private:
    int next_id_;
    std::map<std::string, std::size_t> open_;
    std::vector<int> last_step_;
    std::vector<scenario::Obstacle> obstacles_;
};

}  // namespace frenetix::sim
