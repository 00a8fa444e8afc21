#pragma once

#include <optional>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/enums.hpp>

namespace frenetix::scenario {

struct Bound {
    std::vector<Vec2> points;
    std::optional<LineMarking> line_marking;
    friend bool operator==(const Bound&, const Bound&) = default;
};

struct Adjacent {
    int ref = 0;
    DrivingDirection direction = DrivingDirection::same;
    friend bool operator==(const Adjacent&, const Adjacent&) = default;
};

/// `<stopLine>`: two points (or none, meaning the lanelet's end), a marking and references to the
/// signs and lights that govern it.
struct StopLine {
    std::vector<Vec2> points;
    LineMarking line_marking = LineMarking::solid;
    std::vector<int> traffic_sign_refs;
    std::vector<int> traffic_light_refs;
    friend bool operator==(const StopLine&, const StopLine&) = default;
};

struct Lanelet {
    int id = 0;
    Bound left;
    Bound right;
    /// Point-wise mean of the bounds (CommonRoad's definition); computed by the model, not read.
    std::vector<Vec2> center;
    std::vector<int> predecessors;
    std::vector<int> successors;
    std::optional<Adjacent> adjacent_left;
    std::optional<Adjacent> adjacent_right;
    std::optional<StopLine> stop_line;
    std::vector<LaneletType> types;
    std::vector<RoadUser> user_one_way;
    std::vector<RoadUser> user_bidirectional;
    std::vector<int> traffic_sign_refs;
    std::vector<int> traffic_light_refs;
    /// 2018b `<speedLimit>` in m/s. 2020a files express limits as traffic signs instead; use
    /// Scenario::speed_limit() to get the limit whatever the source.
    std::optional<double> speed_limit_2018b;

    [[nodiscard]] bool has_type(LaneletType t) const;
    friend bool operator==(const Lanelet&, const Lanelet&) = default;
};

}  // namespace frenetix::scenario
