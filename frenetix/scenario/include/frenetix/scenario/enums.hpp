#pragma once

#include <optional>
#include <string_view>

namespace frenetix::scenario {

enum class FormatVersion { v2018b, v2020a };

enum class LineMarking { dashed, solid, broad_dashed, broad_solid, unknown, no_marking };

enum class DrivingDirection { same, opposite };

/// 2020a `laneletType` values. `restricted_area` is spelled as in the XSD.
enum class LaneletType {
    urban,
    interstate,
    country,
    highway,
    sidewalk,
    crosswalk,
    bus_lane,
    bicycle_lane,
    exit_ramp,
    main_carriage_way,
    access_ramp,
    shoulder,
    drive_way,
    bus_stop,
    intersection,
    border,
    parking,
    restricted,
    restricted_area,
    unknown
};

/// Road users in `userOneWay` / `userBidirectional`.
enum class RoadUser {
    vehicle,
    car,
    truck,
    bus,
    priority_vehicle,
    motorcycle,
    bicycle,
    pedestrian,
    train,
    taxi
};

enum class ObstacleRole { static_obstacle, dynamic_obstacle, environment, phantom };

/// Obstacle types of static, dynamic and environment obstacles (one enum: 2018b files use the same
/// `<type>` element for all roles).
enum class ObstacleType {
    unknown,
    car,
    truck,
    bus,
    motorcycle,
    bicycle,
    pedestrian,
    priority_vehicle,
    parked_vehicle,
    construction_zone,
    train,
    road_boundary,
    taxi,
    building,
    pillar,
    median_strip
};

enum class TrafficLightColor { red, red_yellow, yellow, green, inactive };

enum class TrafficLightDirection {
    right,
    straight,
    left,
    left_straight,
    straight_right,
    left_right,
    all
};

// Names as written in CommonRoad XML. from_xml returns nullopt for an unknown spelling so that the
// reader can name the element and the bad value in its error.
[[nodiscard]] std::string_view to_xml(FormatVersion v);
[[nodiscard]] std::string_view to_xml(LineMarking v);
[[nodiscard]] std::string_view to_xml(DrivingDirection v);
[[nodiscard]] std::string_view to_xml(LaneletType v);
[[nodiscard]] std::string_view to_xml(RoadUser v);
[[nodiscard]] std::string_view to_xml(ObstacleType v);
[[nodiscard]] std::string_view to_xml(TrafficLightColor v);
[[nodiscard]] std::string_view to_xml(TrafficLightDirection v);

template <class E>
[[nodiscard]] std::optional<E> from_xml(std::string_view text);

}  // namespace frenetix::scenario
