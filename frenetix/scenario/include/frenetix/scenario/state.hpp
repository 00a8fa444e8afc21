#pragma once

#include <optional>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/shape.hpp>
#include <frenetix/scenario/value.hpp>

namespace frenetix::scenario {

/// A state of an obstacle or an ego initial state. CommonRoad states are an xs:all of optional
/// fields; position, orientation and time are required for these. Uncertain (interval) values are
/// kept as intervals; `value()` gives the representative number.
struct State {
    Vec2 position{};
    /// Set when the file gives the position as a region (`<position>` holding shapes instead of a
    /// `<point>`): the object is somewhere in it. `position` is then the region's centre (the
    /// centre of its bounding box) so that code needing one point has one.
    std::optional<ShapeGroup> position_region;
    RealRange orientation{};
    StepRange time{};
    std::optional<RealRange> velocity;
    std::optional<RealRange> acceleration;
    std::optional<RealRange> yaw_rate;
    std::optional<RealRange> slip_angle;
    std::optional<RealRange> steering_angle;
    friend bool operator==(const State&, const State&) = default;
};

/// The region of a goal: any combination of shapes and lanelet references; a point is kept as a
/// point. Empty means "anywhere".
struct GoalRegion {
    std::vector<Vec2> points;
    ShapeGroup shapes;
    std::vector<int> lanelets;
    [[nodiscard]] bool empty() const {
        return points.empty() && shapes.empty() && lanelets.empty();
    }
    friend bool operator==(const GoalRegion&, const GoalRegion&) = default;
};

/// `<goalState>`: the time interval is required, everything else optional. A goal without position
/// is valid (the vehicle only has to be somewhere at the right time with the right speed).
struct GoalState {
    StepRange time{};
    std::optional<GoalRegion> position;
    std::optional<RealRange> orientation;
    std::optional<RealRange> velocity;
    friend bool operator==(const GoalState&, const GoalState&) = default;
};

}  // namespace frenetix::scenario
