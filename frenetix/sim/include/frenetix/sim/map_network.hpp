#pragma once

#include <map>
#include <string>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::sim {

/// One SUMO edge made of CommonRoad lanelets: neighbours in the same direction that share their
/// start and end cross-sections, lane 0 the rightmost. Its ID is the rightmost lanelet's ID (as
/// CommonRoad's own converter names them), so lane k of edge E is `E_k`.
struct MapEdge {
    std::string id;
    std::vector<int> lanelets;  ///< right to left
    int from = -1, to = -1;     ///< indices into MapNetwork::nodes
    std::vector<double> widths, speeds;
    std::vector<std::vector<Vec2>> centres;  ///< per lane its lanelet's centre line
};

/// Where edges meet: one node per cross-section (pass-through, split, merge) and one per
/// CommonRoad intersection. Its shape runs through every lane end at it, so that netconvert
/// keeps the lanes where the lanelets end (without one it cuts or stretches them by metres).
struct MapNode {
    std::string id;
    Vec2 position{};
    std::vector<Vec2> shape;
    int intersection = -1;  ///< the CommonRoad intersection ID, -1: none
};

/// A lane-to-lane connection: a lanelet's successor, or the path through an intersection's
/// interior lanelets (then `via` lists them and `shape` is their joined centre line).
struct MapConnection {
    int from_edge = -1, from_lane = -1, to_edge = -1, to_lane = -1;
    std::vector<int> via;
    std::vector<Vec2> shape;
    /// Through an intersection: 'l', 'r' or 's' as its incoming lists its first interior
    /// lanelet (successorsLeft, -Right, -Straight); 's' for any other connection.
    char turn = 's';
    /// The CommonRoad traffic light it obeys (its from-lanelet's or stop line's, the one whose
    /// direction covers the turn, else the first; active ones only), -1: none.
    int light = -1;
    friend bool operator==(const MapConnection&, const MapConnection&) = default;
};

/// The lanelet network as SUMO's plain XML describes it, and the map back.
struct MapNetwork {
    std::vector<MapEdge> edges;
    std::vector<MapNode> nodes;
    std::vector<MapConnection> connections;
    /// Normal lanelet -> (edge index, lane index).
    std::map<int, std::pair<int, int>> lane_of;
    /// Interior lanelets (of an intersection): not edges, their paths are connections.
    std::vector<int> interior;
    /// What the conversion could not express, each naming the lanelets (listed, not fatal):
    /// neighbours that do not share their cross-sections become separate edges, so SUMO cannot
    /// change lanes between them; two interior paths between the same lanes keep the first.
    std::vector<std::string> notes;

    [[nodiscard]] const MapEdge* edge_of_lanelet(int lanelet) const;
    /// The SUMO lane ID of a normal lanelet ("" for an interior or unknown one).
    [[nodiscard]] std::string lane_id(int lanelet) const;
};

/// Speeds by road type where a lanelet has no speed-limit sign: urban 50 km/h, country roads
/// 100 km/h, highways 130 km/h; never below `at_least` (the fastest recorded vehicle on it).
struct SpeedDefaults {
    double urban_mps = 50.0 / 3.6;
    double country_mps = 100.0 / 3.6;
    double highway_mps = 130.0 / 3.6;
};

/// Builds the network of `s`'s lanelets. `min_speed` gives per lanelet a speed the lane must
/// allow at least (e.g. the fastest recorded vehicle on it); missing lanelets need none. Throws
/// std::runtime_error naming the lanelets when an edge would start and end at one node.
[[nodiscard]] MapNetwork plan_network(const scenario::Scenario& s,
                                      const std::map<int, double>& min_speed = {},
                                      const SpeedDefaults& speeds = {});

/// SUMO's plain XML of the network (netconvert's --node-files, --edge-files, --connection-files):
/// every lane with its lanelet's centre line, width and speed; every connection explicit, and an
/// edge without successors said to have none, so that netconvert guesses nothing.
[[nodiscard]] std::string nodes_xml(const MapNetwork& n);
[[nodiscard]] std::string edges_xml(const MapNetwork& n);
[[nodiscard]] std::string connections_xml(const MapNetwork& n);

/// Whether a connection ending at node `node` (an index into `n.nodes`) obeys a traffic light:
/// netconvert makes it a traffic_light junction.
[[nodiscard]] bool signalled(const MapNetwork& n, int node);

/// SUMO's plain XML of the traffic lights (netconvert's --tllogic-files; "" without any): per
/// signalled node a static program named by the node, its links the connections ending there in
/// the network's order, SUMO's step k showing what CommonRoad's lights show at step
/// `step_at_start` + k. Green is 'G' straight on and 'g' turning (giving way to the straight
/// links, as CommonRoad's converter writes it), yellow 'y', red 'r', red-yellow 'u', inactive
/// 'O', a link no light controls 'o' (giving way); equal steps are merged into phases over the
/// least common multiple of the lights' cycles (at most 36,000 steps).
[[nodiscard]] std::string tll_xml(const MapNetwork& n, const scenario::Scenario& s,
                                  int step_at_start);

/// A lanelet's width: the median over its vertices of the distance between its bounds.
[[nodiscard]] double lanelet_width(const scenario::Lanelet& l);

}  // namespace frenetix::sim
