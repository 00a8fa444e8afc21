#pragma once

#include <optional>
#include <vector>

#include <frenetix/scenario/enums.hpp>
#include <frenetix/scenario/shape.hpp>
#include <frenetix/scenario/state.hpp>

namespace frenetix::scenario {

/// An occupancy of a set-based prediction (`_S-` scenarios): the region covered during `time`.
struct Occupancy {
    StepRange time{};
    ShapeGroup shape;
    friend bool operator==(const Occupancy&, const Occupancy&) = default;
};

/// Indicator and light state of a vehicle at one time step.
struct SignalState {
    StepRange time{};
    std::optional<bool> horn;
    std::optional<bool> indicator_left;
    std::optional<bool> indicator_right;
    std::optional<bool> braking_lights;
    std::optional<bool> hazard_warning_lights;
    std::optional<bool> flashing_blue_lights;
    friend bool operator==(const SignalState&, const SignalState&) = default;
};

/// One obstacle of any role. Dynamic obstacles carry a trajectory, an occupancy set, or neither
/// (interactive `.cr.xml` files only give the current state; nothing may be assumed about the
/// future). Environment obstacles have no state; phantom obstacles only an occupancy set.
struct Obstacle {
    int id = 0;
    ObstacleRole role = ObstacleRole::dynamic_obstacle;
    ObstacleType type = ObstacleType::unknown;
    ShapeGroup shape;
    std::optional<State> initial_state;
    std::vector<State> trajectory;  ///< states after the initial one, increasing time
    std::vector<Occupancy> occupancy_set;
    std::optional<SignalState> initial_signal_state;
    std::vector<SignalState> signal_series;

    /// First and last time step at which the obstacle is known to exist (initial state through the
    /// last trajectory state or occupancy). nullopt for obstacles without a state.
    [[nodiscard]] std::optional<StepRange> lifetime() const;
    friend bool operator==(const Obstacle&, const Obstacle&) = default;
};

}  // namespace frenetix::scenario
