#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/lanelet.hpp>

namespace frenetix::sim {

/// One lane of a SUMO network (netconvert's output), normal or internal (through a junction).
struct NetLane {
    std::string id, edge;
    int index = 0;  ///< on its edge, 0 rightmost
    bool internal = false;
    double width = 3.2, speed = 0.0;
    std::vector<Vec2> shape;  ///< the centre line
    /// SUMO's length (positions along the lane are in these units): all lanes of an edge get
    /// the same one, their mean, so that a lane's own shape may be longer or shorter.
    double length = 0.0;
};

/// A SUMO network's lanes and which lane leads into which (through the connections' `via`).
struct NetGraph {
    std::vector<NetLane> lanes;                                ///< in the file's order
    std::vector<std::pair<int, int>> links;                    ///< (from, to) indices into `lanes`
    [[nodiscard]] int find(const std::string& lane_id) const;  ///< index, -1: none
};

/// Reads `net` (a .net.xml). Throws std::runtime_error naming the file and element when it is
/// not readable or a lane has no shape.
[[nodiscard]] NetGraph read_net(const std::filesystem::path& net);

/// The CommonRoad twin of the network: lanelet i + 1 is lane i, its bounds the centre line moved
/// half the lane's width to each side (neighbouring lanes of a normal edge share one bound, the
/// mean of theirs), successors and predecessors from the links, lanes of one normal edge
/// adjacent in the same direction. Normal lanes get `type`, internal ones are intersection
/// lanelets; lanelet i + 1 refers to the traffic sign `signs[i]`.
[[nodiscard]] std::vector<scenario::Lanelet> lanelets_of(const NetGraph& g,
                                                         scenario::LaneletType type,
                                                         const std::vector<int>& signs);

/// The point at arc length s along a polyline (clamped to its ends) and the heading there.
[[nodiscard]] std::pair<Vec2, double> point_along(const std::vector<Vec2>& line, double s);
/// A polyline's length.
[[nodiscard]] double length_of(const std::vector<Vec2>& line);
/// The polyline moved d to its left (each vertex along the bisector of its segments' normals).
[[nodiscard]] std::vector<Vec2> offset_polyline(const std::vector<Vec2>& line, double d);

}  // namespace frenetix::sim
