// A scenario's recorded vehicles as SUMO routes on the network made from its lanelets: each
// departs where and as fast as it was recorded at its first step and follows the edges of the
// lanelets it drove; what SUMO cannot drive stays in the scenario, replayed as recorded.
#include <algorithm>
#include <cmath>
#include <set>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/sim/recorded_traffic.hpp>

#include "generator_draw.hpp"
#include "map_geometry.hpp"

namespace frenetix::sim {

namespace {

using scenario::Lanelet;
using scenario::Obstacle;
using scenario::ObstacleType;
using scenario::Scenario;
using scenario::State;

/// Where a point lies on one lanelet, if it does and heads its way.
struct OnLanelet {
    int id = -1;
    double lateral = 0.0;
};

/// The lanelets' outlines and boxes, to find the lanelets under a point.
class Locator {
  public:
    explicit Locator(const Scenario& s) : s_(s) {
        for (const Lanelet& l : s.lanelets()) {
            std::vector<Vec2> ring = l.left.points;
            ring.insert(ring.end(), l.right.points.rbegin(), l.right.points.rend());
            Box box{ring.front(), ring.front()};
            for (const Vec2& p : ring) {
                box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y)};
                box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y)};
            }
            items_.push_back({l.id, std::move(ring), box});
        }
    }

    /// The lanelets under `p` whose centre line runs within 60 degrees of `heading`.
    [[nodiscard]] std::vector<OnLanelet> under(Vec2 p, double heading) const {
        std::vector<OnLanelet> out;
        for (const auto& it : items_) {
            if (p.x < it.box.lo.x || p.x > it.box.hi.x || p.y < it.box.lo.y || p.y > it.box.hi.y ||
                !point_in_polygon(p, it.ring, 1e-6))
                continue;
            const LinePlace at = place_on(s_.find_lanelet(it.id)->center, p);
            if (std::abs(wrap_to_pi(heading - at.heading)) < kPi / 3.0)
                out.push_back({it.id, at.lateral});
        }
        return out;
    }

  private:
    struct Box {
        Vec2 lo, hi;
    };
    struct Item {
        int id;
        std::vector<Vec2> ring;
        Box box;
    };
    const Scenario& s_;
    std::vector<Item> items_;
};

/// How well lanelet `id` continues from `prev`: itself, a successor, a neighbour, anything.
int continuity(const Scenario& s, int prev, int id) {
    if (prev < 0)
        return 3;
    if (prev == id)
        return 0;
    const Lanelet& p = *s.find_lanelet(prev);
    if (std::find(p.successors.begin(), p.successors.end(), id) != p.successors.end())
        return 1;
    if ((p.adjacent_left && p.adjacent_left->ref == id) ||
        (p.adjacent_right && p.adjacent_right->ref == id))
        return 2;
    return 3;
}

std::vector<State> states_of(const Obstacle& o) {
    std::vector<State> out;
    if (o.initial_state)
        out.push_back(*o.initial_state);
    out.insert(out.end(), o.trajectory.begin(), o.trajectory.end());
    return out;
}

std::vector<int> driven(const Scenario& s, const Locator& where, const Obstacle& o) {
    std::vector<int> out;
    int prev = -1;
    for (const State& st : states_of(o)) {
        const auto found = where.under(st.position, st.orientation.value());
        int best = -1;
        std::pair<int, double> rank{4, 0.0};
        for (const auto& f : found) {
            const std::pair<int, double> r{continuity(s, prev, f.id), std::abs(f.lateral)};
            if (r < rank) {
                rank = r;
                best = f.id;
            }
        }
        out.push_back(best);
        if (best >= 0)
            prev = best;
    }
    return out;
}

double top_speed(const Obstacle& o) {
    double v = 0.0;
    for (const State& st : states_of(o))
        v = std::max(v, st.velocity ? st.velocity->value() : 0.0);
    return v;
}

double length_of_shape(const Obstacle& o, bool width) {
    if (!o.shape.empty()) {
        if (const auto* r = std::get_if<scenario::Rectangle>(&o.shape.front()))
            return width ? r->width : r->length;
        if (const auto* c = std::get_if<scenario::Circle>(&o.shape.front()))
            return 2.0 * c->radius;
    }
    return width ? 1.8 : 4.5;
}

std::string_view vclass_of(ObstacleType t) {
    switch (t) {
        case ObstacleType::truck:
            return "truck";
        case ObstacleType::bus:
            return "bus";
        case ObstacleType::motorcycle:
            return "motorcycle";
        case ObstacleType::taxi:
            return "taxi";
        case ObstacleType::priority_vehicle:
            return "emergency";
        default:
            return "passenger";
    }
}

}  // namespace

bool sumo_drives(const Obstacle& o) {
    if (o.role != scenario::ObstacleRole::dynamic_obstacle || !o.initial_state)
        return false;
    switch (o.type) {
        case ObstacleType::car:
        case ObstacleType::truck:
        case ObstacleType::bus:
        case ObstacleType::motorcycle:
        case ObstacleType::taxi:
        case ObstacleType::priority_vehicle:
            return true;
        default:
            return false;
    }
}

std::vector<int> lanelets_driven(const Scenario& s, const Obstacle& o) {
    return driven(s, Locator(s), o);
}

std::map<int, double> recorded_speeds(const Scenario& s) {
    const Locator where(s);
    std::map<int, double> out;
    for (const Obstacle& o : s.obstacles()) {
        if (!sumo_drives(o))
            continue;
        const auto states = states_of(o);
        const auto ids = driven(s, where, o);
        for (std::size_t i = 0; i < states.size(); ++i) {
            if (ids[i] >= 0 && states[i].velocity)
                out[ids[i]] = std::max(out[ids[i]], states[i].velocity->value());
        }
    }
    return out;
}

namespace {

/// Routes over the planned network's edge graph.
class Router {
  public:
    explicit Router(const MapNetwork& n) : next_(n.edges.size()) {
        for (const auto& c : n.connections)
            next_[static_cast<std::size_t>(c.from_edge)].insert(c.to_edge);
    }
    /// The edges after `from` up to and including `to` by the fewest edges (at most `limit`),
    /// empty when there is no such path.
    [[nodiscard]] std::vector<int> path(int from, int to, std::size_t limit = 4) const {
        std::map<int, int> back{{from, from}};
        std::vector<int> frontier{from};
        for (std::size_t depth = 0; depth < limit && !back.contains(to); ++depth) {
            std::vector<int> next;
            for (const int e : frontier)
                for (const int n : next_[static_cast<std::size_t>(e)])
                    if (back.emplace(n, e).second)
                        next.push_back(n);
            frontier = std::move(next);
        }
        if (to == from || !back.contains(to))
            return {};
        std::vector<int> out;
        for (int e = to; e != from; e = back.at(e))
            out.push_back(e);
        std::reverse(out.begin(), out.end());
        return out;
    }

  private:
    std::vector<std::set<int>> next_;
};

/// The point at arc length `s` along `line`, before its start along its first segment.
Vec2 extended_point_along(const std::vector<Vec2>& line, double s) {
    if (s >= 0.0 || line.size() < 2)
        return point_along(line, s).first;
    const Vec2 u = line[1] - line[0];
    return line[0] + (s / std::max(norm(u), 1e-9)) * u;
}

/// Where SUMO has a vehicle of `length` with its front at `s` along `shape` (in the shape's
/// units) and `lateral` to its left: its heading the direction from its back to its front
/// along the lane (not the lane's at the front: on a bend they differ by half its length's
/// curvature), its centre half its length behind the front along that heading.
std::pair<Vec2, double> sumo_pose(const std::vector<Vec2>& shape, double s, double lateral,
                                  double length) {
    const auto [front_on_lane, h_front] = point_along(shape, s);
    const Vec2 back_on_lane = extended_point_along(shape, s - length);
    const Vec2 chord = front_on_lane - back_on_lane;
    const double h = norm(chord) > 1e-6 ? std::atan2(chord.y, chord.x) : h_front;
    const Vec2 u{std::cos(h), std::sin(h)};
    const Vec2 front = front_on_lane + lateral * Vec2{-std::sin(h_front), std::cos(h_front)};
    return {front - 0.5 * length * u, h};
}

/// Places one vehicle, or says why it cannot be placed.
class Placer {
  public:
    Placer(const Scenario& s, const MapNetwork& plan, const NetGraph& net)
        : s_(s), plan_(plan), net_(net), where_(s), router_(plan) {}

    /// The departure of `o`, or the reason it cannot depart (then `reason` is set). A vehicle
    /// SUMO cannot insert as recorded at its first step (inside a junction, changing lanes at an
    /// angle to its lane) departs at the first step it can: the .cr.xml replays it until then.
    /// `handover` is set to why its first step could not be the departure where it is later.
    /// No departure before step `not_before`.
    RecordedDeparture place(const Obstacle& o, int not_before, std::string& reason,
                            std::string& handover) const {
        const auto states = states_of(o);
        const auto ids = driven(s_, where_, o);
        const double top = top_speed(o);
        std::string first_reason;
        // Not at its second state: the replay before it would be its initial state alone, which
        // a .cr.xml reader takes for a snapshot to predict from, not for a vehicle gone after it.
        for (std::size_t i = 0; i + 1 < states.size() || i == 0; i += i == 0 ? 2 : 1) {
            std::string why;
            RecordedDeparture d = place_at(o, states, ids, i, why);
            if (why.empty() && d.step < not_before)
                why = "SUMO inserted it off its recorded state at step " + std::to_string(d.step);
            if (why.empty()) {
                d.standing = top < 0.5;
                if (i > 0)
                    handover = first_reason;
                return d;
            }
            if (i == 0)
                first_reason = why;
        }
        reason = first_reason + ", at its first step and every later one";
        return {};
    }

  private:
    /// The departure at state `i` (`ids` the lanelets driven per state), or why there is none.
    RecordedDeparture place_at(const Obstacle& o, const std::vector<State>& states,
                               const std::vector<int>& ids, std::size_t i, std::string& why) const {
        RecordedDeparture d;
        d.obstacle = o.id;
        const State& at = states[i];
        d.step = at.time.start;
        d.speed = std::max(0.0, at.velocity ? at.velocity->value() : 0.0);
        if (ids[i] < 0) {
            why = "on no lanelet in its direction at its first step";
            return d;
        }
        if (plan_.lane_of.find(ids[i]) == plan_.lane_of.end()) {
            why = "starts inside a junction (lanelet " + std::to_string(ids[i]) + ")";
            return d;
        }
        const double heading = at.orientation.value(), length = length_of_shape(o, false);
        const Vec2 front = at.position + 0.5 * length * Vec2{std::cos(heading), std::sin(heading)};
        const int front_lanelet = lanelet_of_front(ids[i], front, heading);
        if (front_lanelet < 0) {
            why = "its front is past the end of lanelet " + std::to_string(ids[i]) +
                  ", inside a junction or off the road";
            return d;
        }
        const int lane = net_.find(plan_.lane_id(front_lanelet));
        if (lane < 0) {
            why = "SUMO's network has no lane " + plan_.lane_id(front_lanelet);
            return d;
        }
        const NetLane& l = net_.lanes[static_cast<std::size_t>(lane)];
        const double shape_length = length_of(l.shape);
        const LinePlace on = place_on(l.shape, front);
        d.lane = l.id;
        const double scale = shape_length > 0 ? l.length / shape_length : 1.0;
        d.pos = std::clamp(on.s * scale, 0.1, l.length);
        // Where it drives within its lane (SUMO's sublane model keeps it there: latAlignment
        // arbitrary); its centre is on the lane, a part of it may be beside (changing lanes).
        d.lateral = std::clamp(on.lateral, -0.5 * l.width, 0.5 * l.width);
        // SUMO inserts it along its lane, its front there: within 4 degrees and 0.25 m of the
        // recorded state (the check allows 5 and 0.3), else it waits for a step where it is.
        const auto [centre, h] = sumo_pose(l.shape, d.pos / scale, d.lateral, length);
        const double angle = std::abs(wrap_to_pi(h - heading)), off = distance(centre, at.position);
        if (angle > 4.0 * kPi / 180.0 || off > 0.25) {
            why = "SUMO would insert it " + xml_number(off) + " m and " +
                  xml_number(angle * 180.0 / kPi) + " deg from its recorded state on lane " + l.id +
                  " (changing lanes, or its front past the lane's end)";
            return d;
        }
        const std::vector<int> rest(ids.begin() + static_cast<std::ptrdiff_t>(i), ids.end());
        d.route = route(front_lanelet, rest, d.repaired);
        return d;
    }

    /// The lanelet under the front: the centre's own or a normal successor of it.
    [[nodiscard]] int lanelet_of_front(int centre, Vec2 front, double heading) const {
        int best = -1, rank = 4;
        for (const auto& f : where_.under(front, heading)) {
            const int r = continuity(s_, centre, f.id);
            if (r < 2 && r < rank) {
                rank = r;
                best = f.id;
            }
        }
        if (best < 0 && where_.under(front, heading).empty())
            best = centre;  // the front just past a dead end or the road's edge: the centre's lane
        return best >= 0 && plan_.lane_of.contains(best) ? best : -1;
    }

    [[nodiscard]] std::vector<std::string> route(int front_lanelet, const std::vector<int>& ids,
                                                 bool& repaired) const {
        std::vector<int> edges{plan_.lane_of.at(front_lanelet).first};
        const auto at = std::find(ids.begin(), ids.end(), front_lanelet);
        for (auto it = at == ids.end() ? ids.begin() : at; it != ids.end(); ++it) {
            const auto lane = plan_.lane_of.find(*it);
            if (*it < 0 || lane == plan_.lane_of.end() || lane->second.first == edges.back())
                continue;
            if (std::find(edges.begin(), edges.end(), lane->second.first) != edges.end())
                continue;  // back on an edge already driven: a recording's jitter, not a loop
            const auto path = router_.path(edges.back(), lane->second.first);
            if (path.empty())
                break;  // no way on through the network: the route ends here
            repaired = repaired || path.size() > 1;
            edges.insert(edges.end(), path.begin(), path.end());
        }
        std::vector<std::string> out;
        for (const int e : edges)
            out.push_back(plan_.edges[static_cast<std::size_t>(e)].id);
        return out;
    }

    const Scenario& s_;
    const MapNetwork& plan_;
    const NetGraph& net_;
    Locator where_;
    Router router_;
};

std::string vtype_xml(const Obstacle& o) {
    return "  <vType id=\"t" + std::to_string(o.id) + "\" vClass=\"" +
           std::string(vclass_of(o.type)) + "\" length=\"" + xml_number(length_of_shape(o, false)) +
           "\" width=\"" + xml_number(length_of_shape(o, true)) + "\" minGap=\"1.5\" maxSpeed=\"" +
           xml_number(std::max(top_speed(o), 1.0)) +
           "\" sigma=\"0\" speedFactor=\"1\" speedDev=\"0\" latAlignment=\"arbitrary\"/>\n";
}

std::string vehicle_xml(const RecordedDeparture& d, double dt) {
    const std::string lane_index = d.lane.substr(d.lane.rfind('_') + 1);
    std::string route;
    for (const auto& e : d.route)
        route += (route.empty() ? "" : " ") + e;
    std::string out = "  <vehicle id=\"" + std::to_string(d.obstacle) + "\" type=\"t" +
                      std::to_string(d.obstacle) + "\" depart=\"" + xml_number(d.step * dt) +
                      "\" departLane=\"" + lane_index + "\" departPos=\"" + xml_number(d.pos) +
                      "\" departPosLat=\"" + xml_number(d.lateral) + "\" departSpeed=\"" +
                      xml_number(d.speed) +
                      // Inserted as recorded, however close to the others: the recording has it
                      // there then (SUMO's checks would delay it, and it would enter elsewhere).
                      "\" insertionChecks=\"none\">\n    <route edges=\"" + route + "\"/>\n";
    if (d.standing)
        out += "    <stop lane=\"" + d.lane + "\" endPos=\"" + xml_number(d.pos) +
               "\" duration=\"100000\"/>\n";
    return out + "  </vehicle>\n";
}

}  // namespace

RecordedTraffic recorded_traffic(const Scenario& s, const MapNetwork& plan, const NetGraph& net,
                                 const std::map<int, int>& not_before) {
    RecordedTraffic out;
    const Placer placer(s, plan, net);
    std::string types;
    for (const Obstacle& o : s.obstacles()) {
        if (!sumo_drives(o)) {
            out.replayed.emplace_back(o.id, o.role == scenario::ObstacleRole::dynamic_obstacle
                                                ? "not a vehicle SUMO drives on lanes"
                                                : "not a dynamic obstacle");
            continue;
        }
        std::string reason, handover;
        const auto after = not_before.find(o.id);
        RecordedDeparture d =
            placer.place(o, after == not_before.end() ? 0 : after->second, reason, handover);
        if (!reason.empty()) {
            out.replayed.emplace_back(o.id, reason);
            continue;
        }
        if (!handover.empty()) {
            out.replayed.emplace_back(o.id, "replayed until step " + std::to_string(d.step - 1) +
                                                ", then driven by SUMO: " + handover);
        }
        types += vtype_xml(o);
        out.departures.push_back(std::move(d));
    }
    // SUMO reads departures in order and silently drops a vehicle listed after a later one.
    std::stable_sort(out.departures.begin(), out.departures.end(),
                     [](const RecordedDeparture& a, const RecordedDeparture& b) {
                         return std::pair(a.step, a.obstacle) < std::pair(b.step, b.obstacle);
                     });
    out.routes_xml = "<routes>\n" + types;
    for (const auto& d : out.departures)
        out.routes_xml += vehicle_xml(d, s.dt());
    out.routes_xml += "</routes>\n";
    return out;
}

}  // namespace frenetix::sim
