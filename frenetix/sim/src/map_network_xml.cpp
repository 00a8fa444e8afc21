// The planned network as SUMO's plain XML, the input of netconvert.
#include <set>
#include <string>

#include <frenetix/sim/map_network.hpp>

#include "generator_draw.hpp"
#include "map_geometry.hpp"

namespace frenetix::sim {

namespace {

std::string points(const std::vector<Vec2>& line) {
    std::string out;
    for (const Vec2& p : line)
        out += (out.empty() ? "" : " ") + xml_number(p.x) + "," + xml_number(p.y);
    return out;
}

/// A lane's or connection's shape: netconvert drops a vertex within 0.1 m (its POSITION_EPS) of
/// the one before, so close pairs are merged first (0.1 mm of margin for the rounding to 4
/// decimals).
std::string line_points(const std::vector<Vec2>& line) {
    return points(merge_close_vertices(line, 0.1001));
}

}  // namespace

std::string nodes_xml(const MapNetwork& n) {
    std::string out = "<nodes>\n";
    for (std::size_t i = 0; i < n.nodes.size(); ++i) {
        const auto& node = n.nodes[i];
        // Priority junctions: netconvert ranks the roads by their edges' priorities (all equal
        // here: CommonRoad's right-of-way is not converted) and their directions. Where a
        // connection obeys a traffic light, a traffic_light junction runs tll_xml's program
        // (conflicting greens still give way by those priorities).
        const bool lights = signalled(n, static_cast<int>(i));
        out += "  <node id=\"" + node.id + "\" x=\"" + xml_number(node.position.x) + "\" y=\"" +
               xml_number(node.position.y) + "\"" +
               (lights                   ? " type=\"traffic_light\""
                : node.intersection >= 0 ? " type=\"priority\""
                                         : "") +
               " shape=\"" + points(node.shape) + "\"/>\n";
    }
    return out + "</nodes>\n";
}

std::string edges_xml(const MapNetwork& n) {
    std::string out = "<edges>\n";
    for (const auto& e : n.edges) {
        out += "  <edge id=\"" + e.id + "\" from=\"" +
               n.nodes[static_cast<std::size_t>(e.from)].id + "\" to=\"" +
               n.nodes[static_cast<std::size_t>(e.to)].id + "\" numLanes=\"" +
               std::to_string(e.lanelets.size()) + "\" spreadType=\"center\" priority=\"1\">\n";
        for (std::size_t k = 0; k < e.lanelets.size(); ++k) {
            out += "    <lane index=\"" + std::to_string(k) + "\" width=\"" +
                   xml_number(e.widths[k]) + "\" speed=\"" + xml_number(e.speeds[k]) +
                   "\" shape=\"" + line_points(e.centres[k]) + "\"/>\n";
        }
        out += "  </edge>\n";
    }
    return out + "</edges>\n";
}

std::string connections_xml(const MapNetwork& n) {
    std::string out = "<connections>\n";
    std::set<int> leaving;
    for (const auto& c : n.connections) {
        leaving.insert(c.from_edge);
        out += "  <connection from=\"" + n.edges[static_cast<std::size_t>(c.from_edge)].id +
               "\" to=\"" + n.edges[static_cast<std::size_t>(c.to_edge)].id + "\" fromLane=\"" +
               std::to_string(c.from_lane) + "\" toLane=\"" + std::to_string(c.to_lane) + "\"" +
               (c.shape.empty() ? "" : " shape=\"" + line_points(c.shape) + "\"") + "/>\n";
    }
    // An edge named without a target has no successors: netconvert would otherwise connect it
    // to whatever leaves its end node.
    for (std::size_t e = 0; e < n.edges.size(); ++e) {
        if (!leaving.contains(static_cast<int>(e)))
            out += "  <connection from=\"" + n.edges[e].id + "\"/>\n";
    }
    return out + "</connections>\n";
}

}  // namespace frenetix::sim
