// A SUMO network read back as lanes and links, and its CommonRoad twin: the templates whose
// roads meet at junctions take their lanelets from what netconvert drew, so that the lanes
// through a junction are the same in both worlds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>

#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/sim/net_lanelets.hpp>
#include <frenetix/sim/scenario_generator.hpp>

namespace frenetix::sim {

namespace fs = std::filesystem;

int NetGraph::find(const std::string& lane_id) const {
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        if (lanes[i].id == lane_id)
            return static_cast<int>(i);
    }
    return -1;
}

namespace {

std::vector<Vec2> parse_shape(const std::string& text) {
    std::vector<Vec2> pts;
    std::istringstream in(text);
    std::string xy;
    while (in >> xy) {
        const auto comma = xy.find(',');
        if (comma == std::string::npos)
            return {};
        const Vec2 p{std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1))};
        // netconvert may repeat a point; a zero-length segment has no direction to offset along.
        if (pts.empty() || std::hypot(p.x - pts.back().x, p.y - pts.back().y) > 1e-6)
            pts.push_back(p);
    }
    return pts;
}

std::string attr(const tinyxml2::XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? v : "";
}

}  // namespace

namespace {

/// The lanes of a network file's edges. An internal lane of one point (netconvert draws them
/// where two edges meet at a cross-section) is not a lane: its ID goes to `collapsed`.
void read_lanes(const fs::path& net, const tinyxml2::XMLElement* root, NetGraph& g,
                std::set<std::string>& collapsed) {
    for (const auto* e = root->FirstChildElement("edge"); e; e = e->NextSiblingElement("edge")) {
        const std::string edge = attr(e, "id");
        const bool internal = attr(e, "function") == "internal";
        if (!internal && !attr(e, "function").empty())
            continue;  // walking areas and crossings: not for vehicles
        for (const auto* l = e->FirstChildElement("lane"); l; l = l->NextSiblingElement("lane")) {
            NetLane lane{attr(l, "id"),
                         edge,
                         l->IntAttribute("index"),
                         internal,
                         l->DoubleAttribute("width", 3.2),
                         l->DoubleAttribute("speed"),
                         parse_shape(attr(l, "shape")),
                         l->DoubleAttribute("length")};
            if (internal && lane.shape.size() == 1) {
                collapsed.insert(lane.id);
                continue;
            }
            if (lane.shape.size() < 2) {
                throw std::runtime_error(net.string() + ": <lane id=\"" + lane.id +
                                         "\"> has no shape of two distinct points");
            }
            g.lanes.push_back(std::move(lane));
        }
    }
}

}  // namespace

NetGraph read_net(const fs::path& net) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(net.c_str()) != tinyxml2::XML_SUCCESS)
        throw std::runtime_error(net.string() + ": not readable XML");
    const auto* root = doc.FirstChildElement("net");
    if (root == nullptr)
        throw std::runtime_error(net.string() + ": no <net> element");
    NetGraph g;
    std::set<std::string> collapsed;
    read_lanes(net, root, g, collapsed);
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < g.lanes.size(); ++i)
        index[g.lanes[i].id] = static_cast<int>(i);
    // Links by lane ID; one through a collapsed lane joins what enters it to what leaves it.
    std::vector<std::pair<std::string, std::string>> links;
    std::multimap<std::string, std::string> out_of_collapsed;
    for (const auto* c = root->FirstChildElement("connection"); c;
         c = c->NextSiblingElement("connection")) {
        const std::string from = attr(c, "from") + "_" + attr(c, "fromLane");
        const std::string via = attr(c, "via");
        const std::string to = via.empty() ? attr(c, "to") + "_" + attr(c, "toLane") : via;
        if (collapsed.contains(from))
            out_of_collapsed.emplace(from, to);
        else
            links.emplace_back(from, to);
    }
    for (const auto& link : links) {
        const std::string& from = link.first;
        const std::string& to = link.second;
        const auto [lo, hi] = collapsed.contains(to)
                                  ? out_of_collapsed.equal_range(to)
                                  : std::pair(out_of_collapsed.end(), out_of_collapsed.end());
        const auto add = [&](const std::string& target) {
            const auto f = index.find(from), t = index.find(target);
            if (f != index.end() && t != index.end())
                g.links.emplace_back(f->second, t->second);
        };
        if (!collapsed.contains(to))
            add(to);
        for (auto it = lo; it != hi; ++it)
            add(it->second);
    }
    return g;
}

double length_of(const std::vector<Vec2>& line) {
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
        s += std::hypot(line[i + 1].x - line[i].x, line[i + 1].y - line[i].y);
    return s;
}

std::pair<Vec2, double> point_along(const std::vector<Vec2>& line, double s) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double len = std::hypot(ab.x, ab.y);
        if (s <= len || i + 2 == line.size()) {
            const double t = len > 0.0 ? std::clamp(s / len, 0.0, 1.0) : 0.0;
            return {a + t * ab, std::atan2(ab.y, ab.x)};
        }
        s -= len;
    }
    return {line.front(), 0.0};
}

std::vector<Vec2> offset_polyline(const std::vector<Vec2>& line, double d) {
    const std::size_t n = line.size();
    std::vector<Vec2> normals;  // left unit normal of each segment
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Vec2 ab = line[i + 1] - line[i];
        const double len = std::hypot(ab.x, ab.y);
        normals.push_back(Vec2{-ab.y / len, ab.x / len});
    }
    std::vector<Vec2> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = normals[i == 0 ? 0 : i - 1], b = normals[i + 1 == n ? i - 1 : i];
        const Vec2 m = a + b;
        const double len = std::hypot(m.x, m.y);
        // The miter: along the bisector, as far as keeps both segments d away (capped at 2 d
        // where the polyline turns sharply).
        const Vec2 u = len > 1e-9 ? Vec2{m.x / len, m.y / len} : a;
        const double c = std::max(dot(u, a), 0.5);
        out.push_back(line[i] + (d / c) * u);
    }
    return out;
}

std::vector<scenario::Lanelet> lanelets_of(const NetGraph& g, scenario::LaneletType type,
                                           const std::vector<int>& signs) {
    std::vector<scenario::Lanelet> out(g.lanes.size());
    std::map<std::string, int> top;  // an edge's highest lane index
    for (const auto& l : g.lanes)
        top[l.edge] = std::max(top[l.edge], l.index);
    for (std::size_t i = 0; i < g.lanes.size(); ++i) {
        const NetLane& lane = g.lanes[i];
        scenario::Lanelet& l = out[i];
        l.id = static_cast<int>(i) + 1;
        l.left.points = offset_polyline(lane.shape, lane.width / 2);
        l.right.points = offset_polyline(lane.shape, -lane.width / 2);
        if (!lane.internal) {
            l.right.line_marking =
                lane.index == 0 ? scenario::LineMarking::solid : scenario::LineMarking::dashed;
            l.left.line_marking = lane.index == top[lane.edge] ? scenario::LineMarking::solid
                                                               : scenario::LineMarking::dashed;
        }
        l.types = {lane.internal ? scenario::LaneletType::intersection : type};
        l.user_one_way = {scenario::RoadUser::vehicle};
        l.traffic_sign_refs = {signs.at(i)};
    }
    // Lanes side by side on a normal edge: adjacent, one shared bound.
    for (std::size_t i = 0; i < g.lanes.size(); ++i) {
        for (std::size_t j = 0; j < g.lanes.size(); ++j) {
            const NetLane &a = g.lanes[i], &b = g.lanes[j];
            if (a.internal || a.edge != b.edge || b.index != a.index + 1)
                continue;
            out[i].adjacent_left = scenario::Adjacent{out[j].id, scenario::DrivingDirection::same};
            out[j].adjacent_right = scenario::Adjacent{out[i].id, scenario::DrivingDirection::same};
            auto& left = out[i].left.points;
            auto& right = out[j].right.points;
            if (left.size() == right.size()) {
                for (std::size_t k = 0; k < left.size(); ++k)
                    left[k] = right[k] = 0.5 * (left[k] + right[k]);
            }
        }
    }
    for (const auto& [from, to] : g.links) {
        auto& succ = out[static_cast<std::size_t>(from)].successors;
        auto& pred = out[static_cast<std::size_t>(to)].predecessors;
        if (std::find(succ.begin(), succ.end(), to + 1) == succ.end())
            succ.push_back(to + 1);
        if (std::find(pred.begin(), pred.end(), from + 1) == pred.end())
            pred.push_back(from + 1);
    }
    return out;
}

scenario::Scenario scenario_of(const ScenarioDraft& d, const fs::path& net) {
    if (!d.on_net)
        return d.scenario.value();
    const ProblemOnNet& on = *d.on_net;
    const NetGraph g = read_net(net);
    auto lane_named = [&](const std::string& id) -> const NetLane& {
        const int i = g.find(id);
        if (i < 0)
            throw std::runtime_error(net.string() + ": the draft's lane " + id + " is not there");
        return g.lanes[static_cast<std::size_t>(i)];
    };
    scenario::ScenarioData data;
    data.meta = on.meta;
    // One speed-limit sign per speed the lanes have (netconvert gives turns lower speeds).
    std::vector<int> signs;
    std::map<long, int> sign_of;  // speed in cm/s -> sign
    for (const auto& l : g.lanes) {
        const long key = std::lround(l.speed * 100.0);
        auto [it, added] =
            sign_of.emplace(key, static_cast<int>(g.lanes.size() + sign_of.size()) + 1);
        if (added) {
            char value[32];
            std::snprintf(value, sizeof value, "%.2f", static_cast<double>(key) / 100.0);
            scenario::TrafficSign sign;
            sign.id = it->second;
            sign.elements = {{"274", {value}}};
            sign.position = offset_polyline(l.shape, -l.width).front();
            sign.is_virtual = l.internal;
            data.traffic_signs.push_back(sign);
        }
        signs.push_back(it->second);
    }
    data.lanelets = lanelets_of(g, on.lanelet_type, signs);

    const NetLane& ego = lane_named(d.ego_lane);
    const auto [start, heading] = point_along(ego.shape, d.ego_lane_pos_m);
    scenario::PlanningProblem p;
    p.id = static_cast<int>(g.lanes.size() + sign_of.size()) + 1;
    p.initial_state = scenario::exact_state(start, heading, on.ego_speed_mps, 0);
    p.initial_state.acceleration.reset();
    p.initial_state.yaw_rate = scenario::RealRange::of(0.0);
    p.initial_state.slip_angle = scenario::RealRange::of(0.0);
    scenario::GoalState gs;
    gs.time = scenario::StepRange::between(on.goal_first_step, on.goal_last_step);
    gs.position = scenario::GoalRegion{};
    for (const auto& id : on.goal_lanes) {
        const NetLane& goal = lane_named(id);
        const auto [mid, along] = point_along(goal.shape, on.goal_pos_m + on.goal_length_m / 2);
        // Narrower than the lane, so that each box lies on its lane only.
        gs.position->shapes.push_back(
            scenario::Rectangle{on.goal_length_m, goal.width - 1.0, mid, along});
    }
    p.goal_states.push_back(gs);
    data.planning_problems.push_back(std::move(p));
    return scenario::Scenario::create(std::move(data), net.string());
}

}  // namespace frenetix::sim
