// Random traffic on a converted real map: seeded arrivals on the entry edges, random routes
// through the connections, and the ego's entry kept clear as the generator's templates keep it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <tinyxml2.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/sim/net_lanelets.hpp>
#include <frenetix/sim/random_traffic.hpp>

#include "generator_draw.hpp"
#include "map_geometry.hpp"

namespace frenetix::sim {

namespace {

constexpr int kMaxRouteEdges = 40;
constexpr double kTruckShare = 0.1;
constexpr int kMaxPresimulationSteps = 600;

/// Per edge the edges its connections lead to, each once, in index order.
std::vector<std::vector<int>> successors(const MapNetwork& n) {
    std::vector<std::set<int>> next(n.edges.size());
    for (const auto& c : n.connections)
        next[static_cast<std::size_t>(c.from_edge)].insert(c.to_edge);
    std::vector<std::vector<int>> out;
    out.reserve(next.size());
    for (const auto& s : next)
        out.emplace_back(s.begin(), s.end());
    return out;
}

double edge_speed(const MapEdge& e) {
    return e.speeds.empty() ? 50.0 / 3.6 : *std::max_element(e.speeds.begin(), e.speeds.end());
}

/// The connections' lengths between edges: the shortest per pair (a path through a junction
/// has the shape of its interior lanelets; a successor at one cross-section none).
std::map<std::pair<int, int>, double> link_lengths(const MapNetwork& n) {
    std::map<std::pair<int, int>, double> out;
    for (const auto& c : n.connections) {
        const double len = c.shape.size() > 1 ? length_of(c.shape) : 0.0;
        const auto key = std::make_pair(c.from_edge, c.to_edge);
        const auto it = out.find(key);
        if (it == out.end() || len < it->second)
            out[key] = len;
    }
    return out;
}

/// How long traffic takes at the lanes' speeds to reach every edge's end from the nearest entry:
/// the longest of those times (Bellman-Ford on the small graph, deterministic).
double fill_time(const MapNetwork& n, const std::vector<std::vector<int>>& next,
                 const std::vector<int>& entries) {
    const auto links = link_lengths(n);
    auto travel = [&](std::size_t e) {
        return length_of(n.edges[e].centres.front()) / edge_speed(n.edges[e]);
    };
    std::vector<double> end(n.edges.size(), std::numeric_limits<double>::infinity());
    for (const int e : entries)
        end[static_cast<std::size_t>(e)] = travel(static_cast<std::size_t>(e));
    for (std::size_t round = 0; round < n.edges.size(); ++round) {
        bool changed = false;
        for (std::size_t e = 0; e < n.edges.size(); ++e) {
            if (!std::isfinite(end[e]))
                continue;
            for (const int s : next[e]) {
                const auto to = static_cast<std::size_t>(s);
                const double link = links.at({static_cast<int>(e), s}) / edge_speed(n.edges[to]);
                const double via = end[e] + link + travel(to);
                if (via < end[to] - 1e-9) {
                    end[to] = via;
                    changed = true;
                }
            }
        }
        if (!changed)
            break;
    }
    double longest = 0.0;
    for (const double t : end) {
        if (std::isfinite(t))
            longest = std::max(longest, t);
    }
    return longest;
}

std::vector<std::string> random_route(Draw& r, const MapNetwork& n,
                                      const std::vector<std::vector<int>>& next, int entry) {
    std::vector<int> edges = {entry};
    while (edges.size() < kMaxRouteEdges) {
        const auto& options = next[static_cast<std::size_t>(edges.back())];
        if (options.empty())
            break;
        const int pick =
            options[static_cast<std::size_t>(r.integer(0, static_cast<int>(options.size()) - 1))];
        if (std::find(edges.begin(), edges.end(), pick) != edges.end())
            break;
        edges.push_back(pick);
    }
    std::vector<std::string> ids;
    ids.reserve(edges.size());
    for (const int e : edges)
        ids.push_back(n.edges[static_cast<std::size_t>(e)].id);
    return ids;
}

}  // namespace

RandomTraffic draw_random_traffic(const MapNetwork& n, std::uint64_t seed, int simulation_steps,
                                  double dt) {
    Draw r(seed);
    RandomTraffic t;
    t.seed = seed;
    t.density_per_km = r.uniform(8.0, 20.0);
    t.vehicle_types = vehicle_types(r);
    const auto next = successors(n);
    std::vector<bool> reached(n.edges.size(), false);
    for (const auto& c : n.connections)
        reached[static_cast<std::size_t>(c.to_edge)] = true;
    std::vector<int> entries;
    for (std::size_t e = 0; e < n.edges.size(); ++e) {
        if (!reached[e]) {
            entries.push_back(static_cast<int>(e));
            t.entries.push_back(n.edges[e].id);
        }
    }
    if (entries.empty())
        throw std::runtime_error("the network has no entry edge (every edge is some successor)");
    // As the templates do: the time to fill the map at 1/1.2 of the lanes' speeds, plus 5 s.
    t.presimulation_steps =
        std::min(kMaxPresimulationSteps,
                 static_cast<int>(std::ceil(1.2 * fill_time(n, next, entries) / dt)) + 50);
    const double duration = (t.presimulation_steps + simulation_steps) * dt;
    std::vector<RandomDeparture> all;
    for (const int e : entries) {
        const MapEdge& edge = n.edges[static_cast<std::size_t>(e)];
        const double rate = static_cast<double>(edge.lanelets.size()) * t.density_per_km / 1000.0 *
                            0.8 * edge_speed(edge);
        for (double time = 0.0;;) {
            time += -std::log(1.0 - r.uniform(0.0, 1.0)) / rate;
            if (time >= duration)
                break;
            RandomDeparture d;
            d.time = time;
            d.truck = r.uniform(0.0, 1.0) < kTruckShare;
            d.route = random_route(r, n, next, e);
            all.push_back(std::move(d));
        }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const auto& a, const auto& b) { return a.time < b.time; });
    for (std::size_t k = 0; k < all.size(); ++k)
        all[k].id = std::to_string(k);
    t.departures = std::move(all);
    return t;
}

std::string random_routes_xml(const RandomTraffic& t) {
    std::string out =
        "<?xml version=\"1.0\" ?>\n<!-- random traffic drawn by frenetix "
        "make-interactive, seed " +
        std::to_string(t.seed) + " -->\n<routes>\n" + t.vehicle_types;
    for (const auto& d : t.departures) {
        std::string edges;
        for (const auto& e : d.route)
            edges += (edges.empty() ? "" : " ") + e;
        // SUMO drops a vehicle listed out of departure order; "best" picks the lane that takes
        // it furthest along its route, "max" the fastest safe speed there.
        out += "  <vehicle id=\"" + d.id + "\" type=\"" + (d.truck ? "truck" : "car") +
               "\" depart=\"" + xml_number(d.time) +
               "\" departLane=\"best\" departPos=\"base\" departSpeed=\"max\"><route edges=\"" +
               edges + "\"/></vehicle>\n";
    }
    return out + "</routes>\n";
}

std::vector<FcdStep> fcd_steps(const std::filesystem::path& fcd) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(fcd.c_str()) != tinyxml2::XML_SUCCESS)
        throw std::runtime_error(fcd.string() + ": SUMO wrote no readable floating-car output");
    const auto* root = doc.FirstChildElement("fcd-export");
    std::vector<FcdStep> steps;
    for (const auto* t = root ? root->FirstChildElement("timestep") : nullptr; t;
         t = t->NextSiblingElement("timestep")) {
        FcdStep step{t->DoubleAttribute("time"), {}};
        for (const auto* v = t->FirstChildElement("vehicle"); v;
             v = v->NextSiblingElement("vehicle")) {
            step.vehicles.push_back({v->Attribute("id") ? v->Attribute("id") : "",
                                     {v->DoubleAttribute("x"), v->DoubleAttribute("y")},
                                     v->DoubleAttribute("angle"),
                                     v->DoubleAttribute("speed")});
        }
        steps.push_back(std::move(step));
    }
    return steps;
}

std::vector<FcdPose> last_fcd_poses(const std::filesystem::path& fcd) {
    auto steps = fcd_steps(fcd);
    return steps.empty() ? std::vector<FcdPose>{} : std::move(steps.back().vehicles);
}

namespace {

/// Whether two bodies moving straight at constant speed from `a` and `b` come within `gap` of
/// each other over `horizon` seconds (sampled every 0.1 s).
bool meet(Vec2 a, Vec2 va, Vec2 b, Vec2 vb, double horizon, double gap) {
    for (int k = 0; k * 0.1 <= horizon + 1e-9; ++k) {
        const double t = k * 0.1;
        if (distance(a + t * va, b + t * vb) < gap)
            return true;
    }
    return false;
}

/// Whether the ego driving `path` from its place nearest `start` at `speed` and a vehicle at
/// `b` driving straight on at `vb` come within `gap` in the next `horizon` seconds.
bool meet_along(const std::vector<Vec2>& path, Vec2 start, double speed, Vec2 b, Vec2 vb,
                double horizon, double gap) {
    const double s0 = place_on(path, start).s;
    for (int k = 0; k * 0.1 <= horizon + 1e-9; ++k) {
        const double t = k * 0.1;
        if (distance(point_along(path, s0 + speed * t).first, b + t * vb) < gap)
            return true;
    }
    return false;
}

}  // namespace

std::vector<std::string> in_the_ego_way(const EgoEntry& ego, const std::vector<FcdPose>& vehicles) {
    constexpr double kEgoHalf = 2.5, kCentreBehindFront = 2.3;
    constexpr double kHorizonS = 3.0, kMeetGapM = 3.0;
    const Vec2 along{std::cos(ego.heading), std::sin(ego.heading)};
    const Vec2 left{-along.y, along.x};
    std::vector<std::string> ids;
    for (const auto& v : vehicles) {
        const double theta = (90.0 - v.angle_deg) * kPi / 180.0;
        const Vec2 heading{std::cos(theta), std::sin(theta)};
        const Vec2 centre = v.front - kCentreBehindFront * heading;
        const Vec2 rel = centre - ego.position;
        const double dx = dot(rel, along), dy = dot(rel, left);
        const bool same_way = std::abs(wrap_to_pi(theta - ego.heading)) < kPi / 3.0;
        const double behind = kEgoHalf + 2.0 * v.speed + 8.0;
        const bool close = std::hypot(dx, dy) < 6.0;
        const bool in_lane = same_way && std::abs(dy) < 5.0 && dx > -behind && dx < kEgoHalf + 20.0;
        // Crossing, oncoming or standing in its path: the two driving straight on meet within
        // 3 s (a vehicle in the neighbouring lane, 3.5 m across, passes).
        const bool crossing =
            meet(ego.position, ego.speed * along, centre, v.speed * heading, kHorizonS,
                 kMeetGapM) ||
            (ego.path.size() >= 2 && meet_along(ego.path, ego.position, ego.speed, centre,
                                                v.speed * heading, kHorizonS, kMeetGapM));
        if (close || in_lane || crossing)
            ids.push_back(v.id);
    }
    return ids;
}

std::vector<std::string> driving_into_the_ego(const EgoEntry& ego,
                                              const std::vector<FcdStep>& later, double enter_s,
                                              const std::set<std::string>& trucks,
                                              double horizon_s) {
    constexpr double kMarginM = 0.5;
    const bool along_path = ego.path.size() >= 2;
    const double s0 = along_path ? place_on(ego.path, ego.position).s : 0.0;
    const Vec2 ahead{std::cos(ego.heading), std::sin(ego.heading)};
    std::set<std::string> found;
    std::vector<std::string> ids;  // in the order they are first found
    for (const auto& step : later) {
        const double t = step.time - enter_s;
        if (t <= 1e-9 || t > horizon_s + 1e-9)
            continue;
        const auto [centre, heading] =
            along_path ? point_along(ego.path, s0 + ego.speed * t)
                       : std::pair<Vec2, double>{ego.position + ego.speed * t * ahead, ego.heading};
        const OrientedBox body(centre, heading, ego.length + 2 * kMarginM,
                               ego.width + 2 * kMarginM);
        const Vec2 forward{std::cos(heading), std::sin(heading)};
        for (const auto& v : step.vehicles) {
            if (found.contains(v.id))
                continue;
            const bool truck = trucks.contains(v.id);
            const double length = truck ? 7.5 : 5.0, width = truck ? 2.6 : 2.0;
            const double theta = (90.0 - v.angle_deg) * kPi / 180.0;
            const Vec2 its_heading{std::cos(theta), std::sin(theta)};
            const Vec2 its_centre = v.front - 0.5 * length * its_heading;
            if (dot(its_centre - centre, forward) > 0.5 * ego.length)
                continue;  // ahead of the ego: the planner's to avoid
            if (body.overlaps(OrientedBox(its_centre, theta, length, width))) {
                found.insert(v.id);
                ids.push_back(v.id);
            }
        }
    }
    return ids;
}

}  // namespace frenetix::sim
