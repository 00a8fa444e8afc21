#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <frenetix/common/vec2.hpp>

namespace frenetix::sim {

/// A vehicle of the traffic simulation in CommonRoad terms: centre of its box, heading (rad,
/// counter-clockwise from +x), speed.
struct VehicleState {
    std::string id;
    Vec2 center{};
    double theta = 0.0;
    double v = 0.0;
    double length = 0.0;
    double width = 0.0;
    std::string vehicle_class;  ///< SUMO vClass ("passenger", "truck", "bus", "bicycle", ...)
};

/// Where the ego is: centre, heading, speed (CommonRoad terms).
struct EgoPose {
    Vec2 center{};
    double theta = 0.0;
    double v = 0.0;
};

/// Any failure of the traffic simulation: the simulator missing or dying, a port in use, a
/// malformed input, an ego that cannot be inserted. The message names the cause.
class SimulationError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The traffic around the ego, advanced one time step at a time. SUMO implements it; tests can use
/// a scripted stand-in.
class TrafficSimulator {
  public:
    virtual ~TrafficSimulator() = default;
    /// Puts the ego into the simulation (once, before the first step).
    virtual void insert_ego(const EgoPose& pose, double length, double width) = 0;
    /// Moves the ego to where the planner drove it (before each step).
    virtual void move_ego(const EgoPose& pose) = 0;
    /// Advances the simulation by one time step.
    virtual void step() = 0;
    /// Every other vehicle currently in the simulation.
    [[nodiscard]] virtual std::vector<VehicleState> vehicles() = 0;
};

}  // namespace frenetix::sim
