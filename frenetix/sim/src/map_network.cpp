// A CommonRoad lanelet network as SUMO edges, nodes and connections: neighbours sharing their
// cross-sections become one edge, an intersection's interior lanelets become connections through
// one junction node, successors become explicit lane-to-lane connections. Nothing is guessed.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <set>
#include <stdexcept>

#include <frenetix/common/polyline.hpp>
#include <frenetix/sim/map_network.hpp>

#include "map_geometry.hpp"
#include "map_lights.hpp"

namespace frenetix::sim {

namespace {

using scenario::Lanelet;
using scenario::Scenario;

/// Neighbours further apart than this at a lane end are not one edge (their lanes would not start
/// at one cross-section, which SUMO's edges need).
constexpr double kSharedSectionM = 0.5;

/// Union-find over the ends of edges (and one slot per intersection).
class Slots {
  public:
    explicit Slots(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    std::size_t root(std::size_t i) {
        while (parent_[i] != i)
            i = parent_[i] = parent_[parent_[i]];
        return i;
    }
    void join(std::size_t a, std::size_t b) {
        a = root(a);
        b = root(b);
        if (a != b)
            parent_[std::max(a, b)] = std::min(a, b);  // the smaller root: independent of order
    }

  private:
    std::vector<std::size_t> parent_;
};

bool same_direction(const std::optional<scenario::Adjacent>& a) {
    return a && a->direction == scenario::DrivingDirection::same;
}

/// The lanelets of every intersection's incomings' successors (the lanes through it), with the
/// intersection's index; incoming lanelets themselves never count as interior.
std::map<int, int> interior_lanelets(const Scenario& s) {
    std::set<int> incoming;
    for (const auto& x : s.data().intersections)
        for (const auto& in : x.incomings)
            incoming.insert(in.incoming_lanelets.begin(), in.incoming_lanelets.end());
    std::map<int, int> out;
    const auto& xs = s.data().intersections;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        for (const auto& in : xs[k].incomings) {
            for (const auto* list :
                 {&in.successors_right, &in.successors_straight, &in.successors_left}) {
                for (const int id : *list) {
                    if (!incoming.contains(id) && s.find_lanelet(id) != nullptr)
                        out.emplace(id, static_cast<int>(k));
                }
            }
        }
    }
    return out;
}

class Planner {
  public:
    Planner(const Scenario& s, const std::map<int, double>& min_speed, const SpeedDefaults& sp)
        : s_(s), min_speed_(min_speed), speeds_(sp), interior_(interior_lanelets(s)) {
        for (const Lanelet& l : s.lanelets()) {
            successors_[l.id].insert(l.successors.begin(), l.successors.end());
            for (const int p : l.predecessors)
                successors_[p].insert(l.id);
        }
        absorb_stubs();
    }

    MapNetwork run() {
        // A lanelet that starts and ends at one junction (between two of an intersection's
        // interior lanelets, or between two intersections the successors join into one), or
        // that leads out of one back into it, is inside it: it becomes interior too and the
        // network is planned again.
        for (int round = 0;; ++round) {
            net_ = {};
            for (const auto& [id, k] : interior_)
                net_.interior.push_back(id);
            group_edges();
            for (std::size_t e = 0; e < net_.edges.size(); ++e)
                for (std::size_t k = 0; k < net_.edges[e].lanelets.size(); ++k)
                    net_.lane_of[net_.edges[e].lanelets[k]] = {static_cast<int>(e),
                                                               static_cast<int>(k)};
            Slots slots(2 * net_.edges.size() + s_.data().intersections.size());
            connect(slots);
            make_nodes(slots);
            const auto inside = edges_inside_junctions();
            if (inside.empty())
                return std::move(net_);
            if (round == 20) {
                throw std::runtime_error(
                    s_.origin() + ": lanelet " +
                    std::to_string(net_.edges[inside.front().first].lanelets[0]) +
                    " still starts and ends at one junction after 20 rounds");
            }
            const auto& xs = s_.data().intersections;
            for (const auto& entry : inside) {
                const int x = entry.second;  // not a structured binding: lambdas capture it
                const int k = static_cast<int>(
                    std::find_if(xs.begin(), xs.end(),
                                 [x](const scenario::Intersection& i) { return i.id == x; }) -
                    xs.begin());
                for (const int id : net_.edges[entry.first].lanelets)
                    interior_.emplace(id, k);
            }
        }
    }

  private:
    /// The edges inside an intersection's node, with its CommonRoad ID: an edge from the node to
    /// itself, and the edges of a way out of it back into it through other nodes that are no
    /// junctions, 60 m long at most (the lanes between the two halves of a divided road's crossing,
    /// USA_Lanker-1_3, which the junction's outline covers and netconvert cuts to 0.1 m).
    /// Throws std::runtime_error naming the lanelet when an edge starts and ends at a node that
    /// is no junction.
    [[nodiscard]] std::vector<std::pair<std::size_t, int>> edges_inside_junctions() const {
        constexpr double kReturnM = 60.0;
        std::vector<std::vector<std::size_t>> leaving(net_.nodes.size());
        for (std::size_t e = 0; e < net_.edges.size(); ++e)
            leaving[static_cast<std::size_t>(net_.edges[e].from)].push_back(e);
        auto junction = [&](int node) {
            return net_.nodes[static_cast<std::size_t>(node)].intersection;
        };
        std::set<std::size_t> inside;
        std::vector<std::pair<std::size_t, int>> out;
        auto absorb = [&](std::size_t e, int x) {
            if (inside.insert(e).second)
                out.emplace_back(e, x);
        };
        for (std::size_t e = 0; e < net_.edges.size(); ++e) {
            const MapEdge& edge = net_.edges[e];
            if (edge.from == edge.to && junction(edge.from) < 0) {
                throw std::runtime_error(s_.origin() + ": lanelet " +
                                         std::to_string(edge.lanelets[0]) +
                                         " starts and ends at one node (a SUMO edge cannot)");
            }
            const int x = junction(edge.from);
            if (x < 0)
                continue;
            // Depth-first along the ways out of the junction, each edge's length its first
            // lane's, until another junction or 60 m.
            std::vector<std::size_t> way;
            std::function<void(std::size_t, double)> walk = [&](std::size_t f, double length) {
                way.push_back(f);
                const double l = length + polyline_length(net_.edges[f].centres[0]);
                const int to = net_.edges[f].to;
                if (to == edge.from && (l <= kReturnM || way.size() == 1)) {
                    for (const std::size_t w : way)
                        absorb(w, x);
                } else if (to != edge.from && junction(to) < 0 && l < kReturnM) {
                    for (const std::size_t g : leaving[static_cast<std::size_t>(to)])
                        if (std::find(way.begin(), way.end(), g) == way.end())
                            walk(g, l);
                }
                way.pop_back();
            };
            walk(e, 0.0);
        }
        return out;
    }

    /// Lanelets shorter than a metre next to an intersection's interior belong to it: netconvert
    /// cannot keep an edge that short (it cuts it to 0.1 m), a connection's shape can.
    void absorb_stubs() {
        constexpr double kStubM = 1.0;
        std::map<int, std::vector<int>> predecessors;
        for (const auto& [from, tos] : successors_)
            for (const int to : tos)
                predecessors[to].push_back(from);
        for (bool grew = true; grew;) {
            grew = false;
            for (const Lanelet& l : s_.lanelets()) {
                if (interior_.contains(l.id) || polyline_length(l.center) >= kStubM)
                    continue;
                std::vector<int> near = predecessors[l.id];
                if (const auto it = successors_.find(l.id); it != successors_.end())
                    near.insert(near.end(), it->second.begin(), it->second.end());
                for (const int n : near) {
                    if (const auto x = interior_.find(n); x != interior_.end()) {
                        interior_.emplace(l.id, x->second);
                        grew = true;
                        break;
                    }
                }
            }
        }
    }

    [[nodiscard]] bool normal(int id) const {
        return s_.find_lanelet(id) != nullptr && !interior_.contains(id);
    }

    /// Whether `left` is `right`'s same-direction left neighbour (both ways) sharing its
    /// start and end cross-sections.
    [[nodiscard]] bool shares(const Lanelet& right, const Lanelet& left) const {
        if (!same_direction(right.adjacent_left) || right.adjacent_left->ref != left.id ||
            !same_direction(left.adjacent_right) || left.adjacent_right->ref != right.id)
            return false;
        return distance(right.left.points.front(), left.right.points.front()) < kSharedSectionM &&
               distance(right.left.points.back(), left.right.points.back()) < kSharedSectionM;
    }

    /// The normal lanelet sharing `l`'s left side, or nullptr.
    [[nodiscard]] const Lanelet* left_of(const Lanelet& l) const {
        if (!same_direction(l.adjacent_left) || !normal(l.adjacent_left->ref))
            return nullptr;
        const Lanelet* n = s_.find_lanelet(l.adjacent_left->ref);
        return shares(l, *n) ? n : nullptr;
    }

    [[nodiscard]] bool has_right_sharer(const Lanelet& l) const {
        if (!same_direction(l.adjacent_right) || !normal(l.adjacent_right->ref))
            return false;
        return shares(*s_.find_lanelet(l.adjacent_right->ref), l);
    }

    void group_edges() {
        std::set<int> taken;
        for (const Lanelet& l : s_.lanelets()) {
            if (!normal(l.id) || has_right_sharer(l) || taken.contains(l.id))
                continue;
            MapEdge e;
            e.id = std::to_string(l.id);
            for (const Lanelet* m = &l; m != nullptr && !taken.contains(m->id); m = left_of(*m)) {
                taken.insert(m->id);
                e.lanelets.push_back(m->id);
                e.widths.push_back(lanelet_width(*m));
                e.speeds.push_back(speed_of(*m));
                e.centres.push_back(m->center);
            }
            net_.edges.push_back(std::move(e));
        }
        for (const Lanelet& l : s_.lanelets()) {
            if (normal(l.id) && !taken.contains(l.id)) {
                // A ring of neighbours with no rightmost member: each its own edge.
                taken.insert(l.id);
                net_.edges.push_back({std::to_string(l.id),
                                      {l.id},
                                      -1,
                                      -1,
                                      {lanelet_width(l)},
                                      {speed_of(l)},
                                      {l.center}});
                net_.notes.push_back("lanelet " + std::to_string(l.id) +
                                     ": its neighbours form a ring; a one-lane edge");
            }
            if (normal(l.id) && same_direction(l.adjacent_left) && normal(l.adjacent_left->ref) &&
                left_of(l) == nullptr)
                net_.notes.push_back("lanelets " + std::to_string(l.id) + " and " +
                                     std::to_string(l.adjacent_left->ref) +
                                     ": neighbours without a shared cross-section, separate "
                                     "edges (no lane change between them in SUMO)");
        }
    }

    [[nodiscard]] double speed_of(const Lanelet& l) const {
        double v = speeds_.urban_mps;
        if (const auto limit = s_.speed_limit(l.id)) {
            v = *limit;
        } else if (l.has_type(scenario::LaneletType::highway) ||
                   l.has_type(scenario::LaneletType::interstate)) {
            v = speeds_.highway_mps;
        } else if (l.has_type(scenario::LaneletType::country)) {
            v = speeds_.country_mps;
        }
        if (const auto it = min_speed_.find(l.id); it != min_speed_.end())
            v = std::max(v, it->second);
        return std::max(v, 1.0);
    }

    /// `l`'s successors, and the lanelets that name it as their predecessor (files are not always
    /// symmetric), in ID order.
    [[nodiscard]] std::vector<int> successors(const Lanelet& l) const {
        std::vector<int> out;
        if (const auto it = successors_.find(l.id); it != successors_.end())
            for (const int id : it->second)
                if (s_.find_lanelet(id) != nullptr)
                    out.push_back(id);
        return out;
    }

    /// Every path from interior lanelet `first` through interior lanelets to a normal one.
    void interior_paths(int first, std::vector<int>& path, std::vector<std::vector<int>>& out) {
        path.push_back(first);
        for (const int next : successors(*s_.find_lanelet(first))) {
            if (normal(next)) {
                path.push_back(next);
                out.push_back(path);
                path.pop_back();
            } else if (std::find(path.begin(), path.end(), next) == path.end() && path.size() < 6) {
                interior_paths(next, path, out);
            }
        }
        path.pop_back();
    }

    void add_connection(MapConnection c) {
        for (const auto& o : net_.connections) {
            if (o.from_edge == c.from_edge && o.from_lane == c.from_lane &&
                o.to_edge == c.to_edge && o.to_lane == c.to_lane) {
                net_.notes.push_back(
                    "lanelet " + std::to_string(net_.edges[c.from_edge].lanelets[c.from_lane]) +
                    ": a second path to lanelet " +
                    std::to_string(net_.edges[c.to_edge].lanelets[c.to_lane]) +
                    " (SUMO has one connection per pair of lanes; the first kept)");
                return;
            }
        }
        net_.connections.push_back(std::move(c));
    }

    void connect(Slots& slots) {
        const std::size_t junction0 = 2 * net_.edges.size();
        for (std::size_t e = 0; e < net_.edges.size(); ++e) {
            for (std::size_t k = 0; k < net_.edges[e].lanelets.size(); ++k) {
                const Lanelet& a = *s_.find_lanelet(net_.edges[e].lanelets[k]);
                for (const int b : successors(a)) {
                    if (normal(b)) {
                        const auto [h, j] = net_.lane_of.at(b);
                        slots.join(2 * e + 1, 2 * static_cast<std::size_t>(h));
                        MapConnection c{static_cast<int>(e), static_cast<int>(k), h, j, {}, {}};
                        c.light = light_for(s_, a, c.turn);
                        add_connection(std::move(c));
                        continue;
                    }
                    std::vector<int> path;
                    std::vector<std::vector<int>> paths;
                    interior_paths(b, path, paths);
                    const std::size_t junction =
                        junction0 + static_cast<std::size_t>(interior_.at(b));
                    slots.join(2 * e + 1, junction);
                    for (const auto& p : paths) {
                        const auto [h, j] = net_.lane_of.at(p.back());
                        slots.join(junction, 2 * static_cast<std::size_t>(h));
                        MapConnection c{static_cast<int>(e), static_cast<int>(k), h, j, {}, {}};
                        c.via.assign(p.begin(), p.end() - 1);
                        for (const int v : c.via)
                            append_line(c.shape, s_.find_lanelet(v)->center);
                        c.turn = turn_of(s_, c.via);
                        c.light = light_for(s_, a, c.turn);
                        add_connection(std::move(c));
                    }
                }
            }
        }
    }

    /// Lanelet `l`'s outline over its last (`end`) or first 30 m of bound vertices (each bound's
    /// vertices up to the first 30 m from its end point, and that one).
    [[nodiscard]] static std::vector<Vec2> near_end(const Lanelet& l, bool end) {
        auto part = [end](std::vector<Vec2> bound) {
            if (end)
                std::reverse(bound.begin(), bound.end());
            std::vector<Vec2> out;
            for (const Vec2 p : bound) {
                out.push_back(p);
                if (distance(p, bound.front()) > 30.0)
                    break;
            }
            return out;
        };
        std::vector<Vec2> left = part(l.left.points), right = part(l.right.points);
        std::vector<Vec2> ring = std::move(left);
        ring.insert(ring.end(), right.rbegin(), right.rend());
        return ring;
    }

    /// The cross-section of edge `e` at its start or end: per lane its right and left bound's
    /// end points, and the lane's outline near them.
    [[nodiscard]] std::vector<Segment> section(std::size_t e, bool end) const {
        std::vector<Segment> out;
        for (const int id : net_.edges[e].lanelets) {
            const Lanelet& l = *s_.find_lanelet(id);
            out.push_back(
                end ? Segment{l.left.points.back(), l.right.points.back(), near_end(l, true)}
                    : Segment{l.right.points.front(), l.left.points.front(), near_end(l, false)});
        }
        return out;
    }

    void make_nodes(Slots& slots) {
        const std::size_t edges = net_.edges.size(), junction0 = 2 * edges;
        std::map<std::size_t, int> node_of_root;
        std::vector<std::vector<Segment>> sections;
        for (std::size_t slot = 0; slot < junction0; ++slot) {
            const std::size_t r = slots.root(slot);
            auto [it, fresh] = node_of_root.emplace(r, static_cast<int>(net_.nodes.size()));
            if (fresh) {
                MapNode n;
                n.id = "n" + std::to_string(net_.nodes.size());
                net_.nodes.push_back(std::move(n));
                sections.emplace_back();
            }
            const std::size_t e = slot / 2;
            const bool end = slot % 2 == 1;
            (end ? net_.edges[e].to : net_.edges[e].from) = it->second;
            for (const auto& seg : section(e, end))
                sections[static_cast<std::size_t>(it->second)].push_back(seg);
        }
        const auto& xs = s_.data().intersections;
        for (std::size_t k = 0; k < xs.size(); ++k) {
            if (const auto it = node_of_root.find(slots.root(junction0 + k));
                it != node_of_root.end())
                net_.nodes[static_cast<std::size_t>(it->second)].intersection = xs[k].id;
        }
        for (std::size_t i = 0; i < net_.nodes.size(); ++i) {
            net_.nodes[i].position = centre_of(sections[i]);
            net_.nodes[i].shape = node_shape(sections[i], net_.nodes[i].intersection >= 0);
        }
    }

    const Scenario& s_;
    const std::map<int, double>& min_speed_;
    SpeedDefaults speeds_;
    std::map<int, int> interior_;  ///< interior lanelet -> intersection index
    std::map<int, std::set<int>> successors_;
    MapNetwork net_;
};

}  // namespace

const MapEdge* MapNetwork::edge_of_lanelet(int lanelet) const {
    const auto it = lane_of.find(lanelet);
    return it == lane_of.end() ? nullptr : &edges[static_cast<std::size_t>(it->second.first)];
}

std::string MapNetwork::lane_id(int lanelet) const {
    const auto it = lane_of.find(lanelet);
    if (it == lane_of.end())
        return "";
    return edges[static_cast<std::size_t>(it->second.first)].id + "_" +
           std::to_string(it->second.second);
}

double lanelet_width(const Lanelet& l) {
    std::vector<double> w;
    const std::size_t n = std::min(l.left.points.size(), l.right.points.size());
    for (std::size_t i = 0; i < n; ++i)
        w.push_back(distance(l.left.points[i], l.right.points[i]));
    if (w.empty())
        return 0.0;
    std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
    return w[w.size() / 2];
}

MapNetwork plan_network(const Scenario& s, const std::map<int, double>& min_speed,
                        const SpeedDefaults& speeds) {
    return Planner(s, min_speed, speeds).run();
}

}  // namespace frenetix::sim
