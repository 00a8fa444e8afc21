// The checks of a real map made interactive: SUMO's lanes where the lanelets are, its
// connections exactly the lanelets' successors and junction paths, the recorded vehicles where
// the recording has them when they enter, and a replay without teleports or collisions.
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/sim/net_lanelets.hpp>
#include <frenetix/sim/real_map.hpp>

#include "generator_draw.hpp"
#include "insertion_poses.hpp"
#include "map_geometry.hpp"
#include "tool_run.hpp"

namespace frenetix::sim {

namespace fs = std::filesystem;

namespace {

constexpr double kLaneTolM = 0.05, kWidthTolM = 0.10;

std::string fixed(double v) {
    std::ostringstream o;
    o.precision(3);
    o << std::fixed << v;
    return o.str();
}

/// Per pair of normal lanes connected in SUMO, the internal lanes between them (in order).
std::map<std::pair<std::string, std::string>, std::vector<int>> net_connections(const NetGraph& g) {
    std::vector<std::vector<int>> next(g.lanes.size());
    for (const auto& [from, to] : g.links)
        next[static_cast<std::size_t>(from)].push_back(to);
    std::map<std::pair<std::string, std::string>, std::vector<int>> out;
    for (std::size_t i = 0; i < g.lanes.size(); ++i) {
        if (g.lanes[i].internal)
            continue;
        // Depth-first through internal lanes (netconvert may split one at a conflict point).
        std::vector<std::pair<int, std::vector<int>>> stack{{static_cast<int>(i), {}}};
        while (!stack.empty()) {
            auto [lane, via] = std::move(stack.back());
            stack.pop_back();
            for (const int n : next[static_cast<std::size_t>(lane)]) {
                if (!g.lanes[static_cast<std::size_t>(n)].internal) {
                    out.emplace(std::pair(g.lanes[i].id, g.lanes[static_cast<std::size_t>(n)].id),
                                via);
                } else if (via.size() < 8) {
                    auto longer = via;
                    longer.push_back(n);
                    stack.emplace_back(n, std::move(longer));
                }
            }
        }
    }
    return out;
}

class Checker {
  public:
    Checker(const RealMapFolder& f, RealMapCheck& c)
        : f_(f), c_(c), net_(read_net(f.folder / (f.id + ".net.xml"))) {}

    void lanes() {
        const auto& s = f_.original;
        for (const auto& [lanelet, at] : f_.network.lane_of) {
            const auto& l = *s.find_lanelet(lanelet);
            const std::string id = f_.network.lane_id(lanelet);
            const int k = net_.find(id);
            if (k < 0) {
                problem("lanelet " + std::to_string(lanelet) + ": SUMO has no lane " + id);
                continue;
            }
            ++c_.lanes;
            const NetLane& lane = net_.lanes[static_cast<std::size_t>(k)];
            const double dev = hausdorff(lane.shape, l.center);
            const double ends = std::max(distance(lane.shape.front(), l.center.front()),
                                         distance(lane.shape.back(), l.center.back()));
            const double width = std::abs(lane.width - lanelet_width(l));
            c_.max_centre_deviation_m = std::max(c_.max_centre_deviation_m, dev);
            c_.max_end_deviation_m = std::max(c_.max_end_deviation_m, ends);
            c_.max_width_deviation_m = std::max(c_.max_width_deviation_m, width);
            if (dev > kLaneTolM || ends > kLaneTolM)
                problem("lanelet " + std::to_string(lanelet) + ": SUMO lane " + id + " is " +
                        fixed(dev) + " m off its centre line, its ends " + fixed(ends) + " m");
            if (width > kWidthTolM)
                problem("lanelet " + std::to_string(lanelet) + ": SUMO lane " + id + " is " +
                        fixed(width) + " m wider or narrower");
        }
    }

    void connections() {
        const auto found = net_connections(net_);
        std::set<std::pair<std::string, std::string>> expected;
        for (const auto& c : f_.network.connections) {
            const auto& from = f_.network.edges[static_cast<std::size_t>(c.from_edge)];
            const auto& to = f_.network.edges[static_cast<std::size_t>(c.to_edge)];
            const std::pair key(from.id + "_" + std::to_string(c.from_lane),
                                to.id + "_" + std::to_string(c.to_lane));
            expected.insert(key);
            const auto it = found.find(key);
            if (it == found.end()) {
                ++c_.connections_missing;
                problem("no SUMO connection " + key.first + " -> " + key.second);
            } else if (!c.shape.empty()) {
                internal(c.shape, it->second, key);
            }
        }
        c_.connections_expected = static_cast<int>(expected.size());
        for (const auto& [key, via] : found) {
            if (!expected.contains(key)) {
                ++c_.connections_extra;
                problem("SUMO connects " + key.first + " -> " + key.second +
                        ", which the lanelets do not");
            }
        }
    }

    void replay(const std::string& sumo);

  private:
    void problem(std::string what) { c_.problems.push_back(std::move(what)); }

    void internal(const std::vector<Vec2>& shape, const std::vector<int>& via,
                  const std::pair<std::string, std::string>& key) {
        std::vector<Vec2> joined;
        for (const int v : via)
            append_line(joined, net_.lanes[static_cast<std::size_t>(v)].shape);
        c_.internal_lanes += static_cast<int>(via.size());
        const double dev = joined.size() < 2 ? 1e9 : hausdorff(joined, shape);
        c_.max_internal_deviation_m = std::max(c_.max_internal_deviation_m, dev);
        if (dev > kLaneTolM)
            problem("internal lane " + key.first + " -> " + key.second + " is " + fixed(dev) +
                    " m off the interior lanelets' centre line");
    }

    const RealMapFolder& f_;
    RealMapCheck& c_;
    NetGraph net_;
};

int statistic(const fs::path& stats, const char* element, const char* attribute) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(stats.c_str()) != tinyxml2::XML_SUCCESS)
        return -1;
    const auto* root = doc.RootElement();
    const auto* e = root ? root->FirstChildElement(element) : nullptr;
    return e ? e->IntAttribute(attribute, -1) : -1;
}

void Checker::replay(const std::string& sumo) {
    const auto& s = f_.original;
    const fs::path fcd = f_.folder / ".check_fcd.xml", stats = f_.folder / ".check_stats.xml",
                   log = f_.folder / ".check_sumo.log";
    const int rc =
        run_tool({sumo, "-c", (f_.folder / (f_.id + ".sumo.cfg")).string(), "--end",
                  xml_number(f_.replay_steps * s.dt()), "--fcd-output", fcd.string(),
                  "--statistic-output", stats.string(), "--time-to-teleport", "60",
                  "--collision.action", "warn", "--collision.check-junctions", "true",
                  // A collision is two boxes overlapping, as the checker has it (by
                  // default SUMO counts any gap under a vehicle's minGap).
                  "--collision.mingap-factor", "0", "--seed", std::to_string(f_.sumo_seed)},
                 log);
    const std::string messages = read_text(log);
    const auto seen = first_seen(fcd);
    c_.teleports = statistic(stats, "teleports", "total");
    c_.collisions = statistic(stats, "safety", "collisions");
    c_.inserted = statistic(stats, "vehicles", "inserted");
    for (const auto& path : {fcd, stats, log})
        fs::remove(path);
    if (rc != 0) {
        problem("sumo failed on the replay (exit " + std::to_string(rc) +
                "): " + messages.substr(0, 400));
        return;
    }
    if (c_.teleports != 0)
        problem("the replay teleports " + std::to_string(c_.teleports) + " vehicles");
    if (c_.collisions != 0)
        problem("the replay has " + std::to_string(c_.collisions) + " collisions");
    if (f_.kind == MapTraffic::random && c_.inserted <= 0)
        problem("SUMO inserted none of the random traffic's vehicles");
    for (const auto& d : f_.traffic.departures) {
        ++c_.vehicles;
        const auto& o = *s.find_obstacle(d.obstacle);
        const std::string who = "vehicle " + std::to_string(d.obstacle);
        const InsertionError e = insertion_error(o, d, seen, s.dt());
        if (!e.present) {
            problem(who + ": not in SUMO at its first step " + std::to_string(d.step));
            continue;
        }
        c_.max_position_error_m = std::max(c_.max_position_error_m, e.position_m);
        c_.max_heading_error_deg = std::max(c_.max_heading_error_deg, e.heading_deg);
        if (e.ok())
            ++c_.placed_as_recorded;
        else
            problem(who + ": enters " + fixed(e.position_m) + " m and " + fixed(e.heading_deg) +
                    " deg from its recorded state");
    }
}

}  // namespace

RealMapCheck check_real_map(const RealMapFolder& f, const std::string& sumo) {
    RealMapCheck c;
    Checker k(f, c);
    k.lanes();
    k.connections();
    k.replay(sumo);
    c.ok = c.problems.empty();
    return c;
}

}  // namespace frenetix::sim
