#pragma once

#include <optional>
#include <string>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/enums.hpp>

namespace frenetix::scenario {

struct TrafficSignElement {
    /// Country-specific code as written, e.g. "274" (DEU max speed) or "R2-1" (USA).
    std::string sign_id;
    /// `additionalValue`s as written (for speed limits: m/s).
    std::vector<std::string> additional_values;
    friend bool operator==(const TrafficSignElement&, const TrafficSignElement&) = default;
};

struct TrafficSign {
    int id = 0;
    std::vector<TrafficSignElement> elements;
    std::optional<Vec2> position;
    std::optional<bool> is_virtual;
    friend bool operator==(const TrafficSign&, const TrafficSign&) = default;
};

struct TrafficLightCycleElement {
    TrafficLightColor color = TrafficLightColor::red;
    int duration = 0;  ///< in time steps
    friend bool operator==(const TrafficLightCycleElement&,
                           const TrafficLightCycleElement&) = default;
};

struct TrafficLight {
    int id = 0;
    std::vector<TrafficLightCycleElement> cycle;
    int time_offset = 0;
    std::optional<Vec2> position;
    std::optional<TrafficLightDirection> direction;
    std::optional<bool> active;

    /// Colour at a time step: the cycle repeats, shifted by time_offset. Throws std::logic_error
    /// for an empty cycle.
    [[nodiscard]] TrafficLightColor color_at(int time_step) const;
    friend bool operator==(const TrafficLight&, const TrafficLight&) = default;
};

struct Incoming {
    int id = 0;
    std::vector<int> incoming_lanelets;
    std::vector<int> successors_right;
    std::vector<int> successors_straight;
    std::vector<int> successors_left;
    std::optional<int> is_left_of;
    friend bool operator==(const Incoming&, const Incoming&) = default;
};

struct Intersection {
    int id = 0;
    std::vector<Incoming> incomings;
    std::vector<int> crossing_lanelets;
    friend bool operator==(const Intersection&, const Intersection&) = default;
};

}  // namespace frenetix::scenario
