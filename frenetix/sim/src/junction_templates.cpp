// The templates whose roads meet at junctions: an on-ramp merge, a lane drop, a T junction and a
// crossroads (signal-free, priority to the main road). The draft is SUMO's plain network and the
// ego's start and goal on SUMO lanes; the lanelets come from the network netconvert builds.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "generator_draw.hpp"

namespace frenetix::sim {

namespace {

constexpr double kLaneWidth = 3.5;

/// A road network in SUMO's plain XML, its routes and their flows (vehicles per second).
struct Plan {
    std::string nodes, edges, connections;
    std::vector<std::pair<std::string, std::string>> routes;  ///< id, edges
    std::vector<std::pair<std::string, double>> flows;        ///< route id, rate
    double speed = 0.0;        ///< the main road's limit (the presimulation fills it at that)
    double fill_length = 0.0;  ///< how far traffic drives before it reaches the ego
};

void node(Plan& p, const std::string& id, double x, double y, const char* type,
          double radius = 0.0) {
    p.nodes += "  <node id=\"" + id + "\" x=\"" + xml_number(x) + "\" y=\"" + xml_number(y) +
               "\" type=\"" + type + "\"" +
               (radius > 0.0 ? " radius=\"" + xml_number(radius) + "\"" : std::string()) + "/>\n";
}

void edge(Plan& p, const std::string& id, const std::string& from, const std::string& to, int lanes,
          double speed, int priority, const std::vector<Vec2>& shape = {}) {
    std::string s;
    for (const Vec2& v : shape)
        s += (s.empty() ? "" : " ") + xml_number(v.x) + "," + xml_number(v.y);
    p.edges += "  <edge id=\"" + id + "\" from=\"" + from + "\" to=\"" + to + "\" numLanes=\"" +
               std::to_string(lanes) + "\" speed=\"" + xml_number(speed) + "\" width=\"" +
               xml_number(kLaneWidth) + "\" priority=\"" + std::to_string(priority) + "\"" +
               (s.empty() ? std::string() : " shape=\"" + s + "\"") + "/>\n";
}

void connection(Plan& p, const std::string& from, const std::string& to, int from_lane,
                int to_lane) {
    p.connections += "  <connection from=\"" + from + "\" to=\"" + to + "\" fromLane=\"" +
                     std::to_string(from_lane) + "\" toLane=\"" + std::to_string(to_lane) +
                     "\"/>\n";
}

/// Traffic: Poisson arrivals on each flow, merged in departure order (SUMO drops vehicles listed
/// out of order), each vehicle on the lane that takes it furthest.
void traffic(Draw& r, const Plan& p, double duration_s, ScenarioDraft& d) {
    std::string out = "<routes>\n" + vehicle_types(r);
    for (const auto& [id, edges] : p.routes)
        out += "  <route id=\"" + id + "\" edges=\"" + edges + "\"/>\n";
    std::vector<std::pair<double, std::string>> departures;
    for (const auto& [route, rate] : p.flows) {
        for (double t = 0.0;;) {
            t += -std::log(1.0 - r.uniform(0.0, 1.0)) / rate;
            if (t >= duration_s)
                break;
            departures.emplace_back(t, route);
        }
    }
    std::stable_sort(departures.begin(), departures.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    int n = 0;
    for (const auto& [t, route] : departures) {
        const bool truck = r.uniform(0.0, 1.0) < 0.1;
        out += "  <vehicle id=\"" + std::to_string(n++) + "\" type=\"" + (truck ? "truck" : "car") +
               "\" route=\"" + route + "\" depart=\"" + xml_number(t) +
               "\" departLane=\"best\" departPos=\"base\" departSpeed=\"desired\"/>\n";
    }
    d.routes_xml = out + "</routes>\n";
    d.drawn.vehicles = n;
}

/// The goal window: from arriving at 110 % of `speed` to arriving at `slow` of it (a driver who
/// waits for a gap), `travel` metres to the goal box of `length`.
std::pair<int, int> window(double travel, double length, double speed, double slow, double dt) {
    const int first = static_cast<int>(std::ceil(travel / (1.1 * speed) / dt));
    const int last = static_cast<int>(std::floor((travel + length) / (slow * speed) / dt));
    return {first, std::max(first + 30, last)};
}

/// On-ramp: a 2- or 3-lane carriageway, a ramp joining it from the right into an acceleration
/// lane that ends after 120 to 220 m. The ego starts on the ramp; the goal is on the carriageway
/// beyond the lane's end.
Plan merge(Draw& r, ScenarioDraft& d) {
    Plan p;
    const int n = r.integer(2, 3);
    p.speed = draw_limit(r);
    const double before = r.uniform(250.0, 400.0), ramp = r.uniform(180.0, 260.0);
    const double rise = r.uniform(15.0, 30.0), accel = r.uniform(120.0, 220.0);
    const double after = r.uniform(250.0, 400.0), density = r.uniform(8.0, 20.0);
    const double right = -n * kLaneWidth;  // the carriageway's right border
    // The ramp: a cosine ease from `rise` below the border to alongside it, then 60 m straight.
    std::vector<Vec2> shape;
    const double x0 = before - ramp, ease = ramp - 60.0;
    for (int i = 0; i <= 40; ++i) {
        const double t = i / 40.0;
        shape.push_back(
            {x0 + t * ease, right - rise * (0.5 + 0.5 * std::cos(std::numbers::pi * t))});
    }
    shape.push_back({before, right});
    node(p, "W", 0.0, 0.0, "dead_end");
    node(p, "R0", shape.front().x, shape.front().y, "dead_end");
    node(p, "J", before, 0.0, "priority");
    node(p, "K", before + accel, 0.0, "priority");
    node(p, "E", before + accel + after, 0.0, "dead_end");
    edge(p, "M1", "W", "J", n, p.speed, 3);
    edge(p, "R", "R0", "J", 1, 0.8 * p.speed, 1, shape);
    edge(p, "M2", "J", "K", n + 1, p.speed, 3);
    edge(p, "M3", "K", "E", n, p.speed, 3);
    connection(p, "R", "M2", 0, 0);
    for (int k = 0; k < n; ++k) {
        connection(p, "M1", "M2", k, k + 1);
        connection(p, "M2", "M3", k + 1, k);
    }
    p.routes = {{"main", "M1 M2 M3"}};
    p.flows = {{"main", n * density / 1000.0 * 0.8 * p.speed}};
    p.fill_length = before;
    auto& on = *d.on_net;
    d.ego_lane = "R_0";
    d.ego_lane_pos_m = r.uniform(20.0, 40.0);
    on.ego_speed_mps = r.uniform(0.55, 0.75) * p.speed;
    on.goal_lanes.clear();
    for (int k = 0; k < n; ++k)
        on.goal_lanes.push_back("M3_" + std::to_string(k));
    on.goal_pos_m = r.uniform(60.0, 0.6 * after);
    const double travel = ramp - d.ego_lane_pos_m + accel + on.goal_pos_m;
    std::tie(on.goal_first_step, on.goal_last_step) =
        window(travel, on.goal_length_m, p.speed, 0.45, d.dt);
    d.drawn.lanes = n;
    d.drawn.length_m = before + accel + after;
    on.meta.tags = {"interstate", "multi_lane", "merging_lanes", "lane_change"};
    return p;
}

/// Lane drop: 2 to 4 lanes become one fewer, the right lane ending at a node 300 to 450 m on.
/// The ego starts on that lane; the goal is beyond the drop.
Plan lane_drop(Draw& r, ScenarioDraft& d) {
    Plan p;
    const int n = r.integer(2, 4);
    p.speed = draw_limit(r);
    const double before = r.uniform(300.0, 450.0), after = r.uniform(250.0, 400.0);
    const double density = r.uniform(8.0, 20.0);
    node(p, "W", 0.0, 0.0, "dead_end");
    node(p, "K", before, 0.0, "priority");
    node(p, "E", before + after, 0.0, "dead_end");
    edge(p, "A", "W", "K", n, p.speed, 3);
    edge(p, "B", "K", "E", n - 1, p.speed, 3);
    for (int k = 1; k < n; ++k)
        connection(p, "A", "B", k, k - 1);
    p.routes = {{"through", "A B"}};
    p.flows = {{"through", (n - 1) * density / 1000.0 * 0.8 * p.speed}};
    p.fill_length = 60.0;
    auto& on = *d.on_net;
    d.ego_lane = "A_0";
    d.ego_lane_pos_m = 60.0;
    d.neighbour_lanes = {"A_1"};
    on.ego_speed_mps = r.uniform(0.6, 0.85) * p.speed;
    on.goal_lanes.clear();
    for (int k = 0; k + 1 < n; ++k)
        on.goal_lanes.push_back("B_" + std::to_string(k));
    on.goal_pos_m = r.uniform(50.0, 0.6 * after);
    const double travel = before - d.ego_lane_pos_m + on.goal_pos_m;
    std::tie(on.goal_first_step, on.goal_last_step) =
        window(travel, on.goal_length_m, p.speed, 0.5, d.dt);
    d.drawn.lanes = n;
    d.drawn.length_m = before + after;
    on.meta.tags = {"interstate", "multi_lane", "lane_change"};
    return p;
}

/// The arms of a junction at the origin: W and E the main road, S (and N for a crossroads) the
/// minor one; arm X's edges are "XC" (towards the junction) and "CX".
struct Arm {
    const char* name;
    double x, y;
    bool main;
};

/// A signal-free junction, priority to the main road (1 or 2 lanes each way, 50 to 70 km/h), the
/// minor road 0.7 times as fast. The ego turns left from the minor road across both streams, or
/// right into one, or left from the main road across the oncoming one (crossroads: or crosses
/// straight over); its goal is on the road it turns into, 25 to 60 m beyond the junction.
Plan junction(Draw& r, ScenarioDraft& d, bool four) {
    Plan p;
    const int lanes = r.integer(1, 2);
    const double limits[] = {50.0 / 3.6, 60.0 / 3.6, 70.0 / 3.6};
    p.speed = limits[r.integer(0, 2)];
    const double minor = 0.7 * p.speed, arm = r.uniform(150.0, 220.0);
    const double radius = r.uniform(8.0, 14.0);
    const double main_rate = r.uniform(250.0, 600.0) / 3600.0;
    const double minor_rate = r.uniform(60.0, 200.0) / 3600.0;
    std::vector<Arm> arms = {
        {"W", -arm, 0.0, true}, {"E", arm, 0.0, true}, {"S", 0.0, -arm, false}};
    if (four)
        arms.push_back({"N", 0.0, arm, false});
    node(p, "C", 0.0, 0.0, "priority", radius);
    for (const Arm& a : arms) {
        node(p, a.name, a.x, a.y, "dead_end");
        const int k = a.main ? lanes : 1;
        const std::string n = a.name;
        edge(p, n + "C", n, "C", k, a.main ? p.speed : minor, a.main ? 3 : 1);
        edge(p, "C" + n, "C", n, k, a.main ? p.speed : minor, a.main ? 3 : 1);
    }
    // Every way through, main-road traffic mostly straight on.
    for (const Arm& from : arms) {
        for (const Arm& to : arms) {
            if (&from == &to)
                continue;
            const std::string f = from.name, t = to.name, id = f + t;
            p.routes.emplace_back(id, f + "C C" + t);
            const bool straight = from.x == -to.x && from.y == -to.y;
            const double share =
                from.main ? (straight ? 0.8 : 0.2 / (arms.size() - 2)) : 1.0 / (arms.size() - 1);
            p.flows.emplace_back(id, (from.main ? main_rate : minor_rate) * share);
        }
    }
    p.fill_length = arm;
    // The ego's manoeuvre: 0 left from the minor road, 1 right from it, 2 left from the main
    // road; a crossroads has 1 straight across instead of right.
    const int how = r.integer(0, 2);
    const char* from = how == 2 ? "E" : "S";
    const char* to = how == 0 ? "W" : how == 2 ? "S" : four ? "N" : "E";
    const bool from_main = how == 2;
    auto& on = *d.on_net;
    const double gap = r.uniform(50.0, 80.0);  // the ego's start, before the junction's centre
    const int ego_lanes = from_main ? lanes : 1;
    // A left turn leaves from the leftmost lane.
    d.ego_lane = std::string(from) + "C_" + std::to_string(how == 1 ? 0 : ego_lanes - 1);
    d.ego_lane_pos_m = arm - gap;
    for (int k = 0; k < ego_lanes; ++k) {
        const std::string lane = std::string(from) + "C_" + std::to_string(k);
        if (lane != d.ego_lane)
            d.neighbour_lanes.push_back(lane);
    }
    on.ego_speed_mps = r.uniform(0.5, 0.8) * (from_main ? p.speed : minor);
    const bool to_main = std::string(to) == "W" || std::string(to) == "E";
    on.goal_lanes.clear();
    for (int k = 0; k < (to_main ? lanes : 1); ++k)
        on.goal_lanes.push_back("C" + std::string(to) + "_" + std::to_string(k));
    on.goal_length_m = 25.0;
    on.goal_pos_m = r.uniform(25.0, 60.0);
    std::tie(on.goal_first_step, on.goal_last_step) =
        window(gap + radius + on.goal_pos_m, on.goal_length_m, p.speed, 0.25, d.dt);
    on.lanelet_type = scenario::LaneletType::urban;
    d.drawn.lanes = lanes;
    d.drawn.length_m = 2 * arm;
    d.drawn.radius_m = radius;
    on.meta.tags = {"urban", "intersection", four ? "four_way" : "t_intersection",
                    how == 1 && !four ? "turn_right"
                    : how == 1        ? "straight"
                                      : "turn_left"};
    d.drawn.density_veh_per_km_lane = 3600.0 * main_rate;  // vehicles per hour and direction
    return p;
}

}  // namespace

ScenarioDraft draft_on_net(ScenarioTemplate t, std::uint64_t seed) {
    Draw r(seed);
    ScenarioDraft d;
    d.id = generated_id(t, seed);
    d.seed = seed;
    d.dt = 0.1;
    d.on_net.emplace();
    d.on_net->meta = generated_meta(t, seed, d.dt);
    Plan p;
    switch (t) {
        case ScenarioTemplate::merge:
            p = merge(r, d);
            break;
        case ScenarioTemplate::lane_drop:
            p = lane_drop(r, d);
            break;
        case ScenarioTemplate::t_junction:
        case ScenarioTemplate::crossroads:
            p = junction(r, d, t == ScenarioTemplate::crossroads);
            break;
        default:
            throw std::logic_error("draft_on_net: " + std::string(to_string(t)) +
                                   " is a carriageway template");
    }
    d.presimulation_steps = static_cast<int>(std::ceil(1.2 * p.fill_length / p.speed / d.dt)) + 50;
    d.simulation_steps = d.on_net->goal_last_step + 10;
    d.drawn.speed_limit_mps = p.speed;
    d.drawn.ego_speed_mps = d.on_net->ego_speed_mps;
    d.drawn.goal_s_m = d.on_net->goal_pos_m;
    d.drawn.goal_first_step = d.on_net->goal_first_step;
    d.drawn.goal_last_step = d.on_net->goal_last_step;
    d.nodes_xml = "<nodes>\n" + p.nodes + "</nodes>\n";
    d.edges_xml = "<edges>\n" + p.edges + "</edges>\n";
    d.connections_xml =
        p.connections.empty() ? "" : "<connections>\n" + p.connections + "</connections>\n";
    traffic(r, p, (d.presimulation_steps + d.simulation_steps) * d.dt, d);
    return d;
}

}  // namespace frenetix::sim
