#include <array>
#include <utility>

#include <frenetix/scenario/enums.hpp>

namespace frenetix::scenario {
namespace {

template <class E, std::size_t N>
using Table = std::array<std::pair<E, std::string_view>, N>;

constexpr Table<FormatVersion, 2> kVersions{
    {{FormatVersion::v2018b, "2018b"}, {FormatVersion::v2020a, "2020a"}}};
constexpr Table<LineMarking, 6> kMarkings{{{LineMarking::dashed, "dashed"},
                                           {LineMarking::solid, "solid"},
                                           {LineMarking::broad_dashed, "broad_dashed"},
                                           {LineMarking::broad_solid, "broad_solid"},
                                           {LineMarking::unknown, "unknown"},
                                           {LineMarking::no_marking, "no_marking"}}};
constexpr Table<DrivingDirection, 2> kDirections{
    {{DrivingDirection::same, "same"}, {DrivingDirection::opposite, "opposite"}}};
constexpr Table<LaneletType, 20> kLaneletTypes{{{LaneletType::urban, "urban"},
                                                {LaneletType::interstate, "interstate"},
                                                {LaneletType::country, "country"},
                                                {LaneletType::highway, "highway"},
                                                {LaneletType::sidewalk, "sidewalk"},
                                                {LaneletType::crosswalk, "crosswalk"},
                                                {LaneletType::bus_lane, "busLane"},
                                                {LaneletType::bicycle_lane, "bicycleLane"},
                                                {LaneletType::exit_ramp, "exitRamp"},
                                                {LaneletType::main_carriage_way, "mainCarriageWay"},
                                                {LaneletType::access_ramp, "accessRamp"},
                                                {LaneletType::shoulder, "shoulder"},
                                                {LaneletType::drive_way, "driveWay"},
                                                {LaneletType::bus_stop, "busStop"},
                                                {LaneletType::intersection, "intersection"},
                                                {LaneletType::border, "border"},
                                                {LaneletType::parking, "parking"},
                                                {LaneletType::restricted, "restricted"},
                                                {LaneletType::restricted_area, "restricted_area"},
                                                {LaneletType::unknown, "unknown"}}};
constexpr Table<RoadUser, 10> kRoadUsers{{{RoadUser::vehicle, "vehicle"},
                                          {RoadUser::car, "car"},
                                          {RoadUser::truck, "truck"},
                                          {RoadUser::bus, "bus"},
                                          {RoadUser::priority_vehicle, "priorityVehicle"},
                                          {RoadUser::motorcycle, "motorcycle"},
                                          {RoadUser::bicycle, "bicycle"},
                                          {RoadUser::pedestrian, "pedestrian"},
                                          {RoadUser::train, "train"},
                                          {RoadUser::taxi, "taxi"}}};
constexpr Table<ObstacleType, 16> kObstacleTypes{
    {{ObstacleType::unknown, "unknown"},
     {ObstacleType::car, "car"},
     {ObstacleType::truck, "truck"},
     {ObstacleType::bus, "bus"},
     {ObstacleType::motorcycle, "motorcycle"},
     {ObstacleType::bicycle, "bicycle"},
     {ObstacleType::pedestrian, "pedestrian"},
     {ObstacleType::priority_vehicle, "priorityVehicle"},
     {ObstacleType::parked_vehicle, "parkedVehicle"},
     {ObstacleType::construction_zone, "constructionZone"},
     {ObstacleType::train, "train"},
     {ObstacleType::road_boundary, "roadBoundary"},
     {ObstacleType::taxi, "taxi"},
     {ObstacleType::building, "building"},
     {ObstacleType::pillar, "pillar"},
     {ObstacleType::median_strip, "median_strip"}}};
constexpr Table<TrafficLightColor, 5> kColors{{{TrafficLightColor::red, "red"},
                                               {TrafficLightColor::red_yellow, "redYellow"},
                                               {TrafficLightColor::yellow, "yellow"},
                                               {TrafficLightColor::green, "green"},
                                               {TrafficLightColor::inactive, "inactive"}}};
constexpr Table<TrafficLightDirection, 7> kLightDirections{
    {{TrafficLightDirection::right, "right"},
     {TrafficLightDirection::straight, "straight"},
     {TrafficLightDirection::left, "left"},
     {TrafficLightDirection::left_straight, "leftStraight"},
     {TrafficLightDirection::straight_right, "straightRight"},
     {TrafficLightDirection::left_right, "leftRight"},
     {TrafficLightDirection::all, "all"}}};

template <class E, std::size_t N>
std::string_view name_of(const Table<E, N>& table, E v) {
    for (const auto& [e, name] : table) {
        if (e == v) {
            return name;
        }
    }
    return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const Table<E, N>& table, std::string_view text) {
    for (const auto& [e, name] : table) {
        if (name == text) {
            return e;
        }
    }
    return std::nullopt;
}

}  // namespace

std::string_view to_xml(FormatVersion v) {
    return name_of(kVersions, v);
}
std::string_view to_xml(LineMarking v) {
    return name_of(kMarkings, v);
}
std::string_view to_xml(DrivingDirection v) {
    return name_of(kDirections, v);
}
std::string_view to_xml(LaneletType v) {
    return name_of(kLaneletTypes, v);
}
std::string_view to_xml(RoadUser v) {
    return name_of(kRoadUsers, v);
}
std::string_view to_xml(ObstacleType v) {
    return name_of(kObstacleTypes, v);
}
std::string_view to_xml(TrafficLightColor v) {
    return name_of(kColors, v);
}
std::string_view to_xml(TrafficLightDirection v) {
    return name_of(kLightDirections, v);
}

template <>
std::optional<FormatVersion> from_xml(std::string_view t) {
    return value_of(kVersions, t);
}
template <>
std::optional<LineMarking> from_xml(std::string_view t) {
    return value_of(kMarkings, t);
}
template <>
std::optional<DrivingDirection> from_xml(std::string_view t) {
    return value_of(kDirections, t);
}
template <>
std::optional<LaneletType> from_xml(std::string_view t) {
    return value_of(kLaneletTypes, t);
}
template <>
std::optional<RoadUser> from_xml(std::string_view t) {
    return value_of(kRoadUsers, t);
}
template <>
std::optional<ObstacleType> from_xml(std::string_view t) {
    return value_of(kObstacleTypes, t);
}
template <>
std::optional<TrafficLightColor> from_xml(std::string_view t) {
    return value_of(kColors, t);
}
template <>
std::optional<TrafficLightDirection> from_xml(std::string_view t) {
    return value_of(kLightDirections, t);
}

}  // namespace frenetix::scenario
