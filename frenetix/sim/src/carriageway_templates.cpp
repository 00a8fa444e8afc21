// The templates on one carriageway (straight, one curve, straight; traffic entering at its start):
// highway (2 to 4 lanes, the goal on the far lane) and overtake (a slow truck ahead of the ego).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include <frenetix/scenario/obstacle_builder.hpp>

#include "generator_draw.hpp"

namespace frenetix::sim {

std::string xml_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

std::string vehicle_types(Draw& r) {
    const double sigma = r.uniform(0.5, 0.7), impatience = r.uniform(0.05, 0.2);
    const double coop = r.uniform(1.0, 3.0), gain = r.uniform(3.0, 20.0);
    std::string out;
    out += "  <vType id=\"car\" vClass=\"passenger\" length=\"" + xml_number(r.uniform(4.0, 5.0)) +
           "\" width=\"1.8\" minGap=\"" + xml_number(r.uniform(2.5, 4.0)) + "\" accel=\"" +
           xml_number(r.uniform(2.0, 2.9)) + "\" decel=\"" + xml_number(r.uniform(4.0, 7.5)) +
           "\" sigma=\"" + xml_number(sigma) + "\" impatience=\"" + xml_number(impatience) +
           "\" lcCooperative=\"" + xml_number(coop) + "\" lcSpeedGain=\"" + xml_number(gain) +
           "\" speedFactor=\"normc(1.0,0.1,0.8,1.2)\" maxSpeed=\"50\"/>\n";
    out +=
        "  <vType id=\"truck\" vClass=\"truck\" length=\"7.5\" width=\"2.6\" minGap=\"4.5\" "
        "accel=\"1.2\" decel=\"4.0\" sigma=\"" +
        xml_number(sigma) + "\" maxSpeed=\"25\"/>\n";
    return out;
}

double draw_limit(Draw& r) {
    const double limits[] = {80.0 / 3.6, 100.0 / 3.6, 120.0 / 3.6};
    return limits[r.integer(0, 2)];
}

namespace {

constexpr double kLaneWidth = 3.5;
constexpr double kSpacing = 2.0;  // lanelet bound vertex spacing
constexpr int kSpeedSignId = 900;

/// The carriageway's middle line: straight, one circular arc (signed radius, 0: none), straight.
struct Road {
    double straight1 = 0.0, arc = 0.0, radius = 0.0, length = 0.0;
    [[nodiscard]] double heading(double s) const {
        if (radius == 0.0 || s <= straight1)
            return 0.0;
        return (std::min(s, straight1 + arc) - straight1) / radius;
    }
    [[nodiscard]] Vec2 centre(double s) const {
        if (radius == 0.0 || s <= straight1)
            return {s, 0.0};
        const double phi = heading(s);
        const Vec2 end{straight1 + radius * std::sin(phi), radius - radius * std::cos(phi)};
        if (s <= straight1 + arc)
            return end;
        return end + (s - straight1 - arc) * Vec2{std::cos(phi), std::sin(phi)};
    }
    /// Point at arc length s and lateral offset d (to the left).
    [[nodiscard]] Vec2 at(double s, double d) const {
        const double th = heading(s);
        return centre(s) + d * Vec2{-std::sin(th), std::cos(th)};
    }
    [[nodiscard]] std::vector<Vec2> line(double d, double spacing) const {
        const int n = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
        std::vector<Vec2> pts;
        for (int i = 0; i <= n; ++i)
            pts.push_back(at(length * i / n, d));
        return pts;
    }
};

/// Lane k's centre offset from the middle line (lane 0 rightmost, as SUMO numbers them).
double lane_offset(int k, int lanes) {
    return (static_cast<double>(k) - 0.5 * (lanes - 1)) * kLaneWidth;
}

scenario::Lanelet lanelet(const Road& road, int k, int lanes) {
    scenario::Lanelet l;
    l.id = k + 1;
    const double d = lane_offset(k, lanes);
    l.right = {road.line(d - kLaneWidth / 2, kSpacing),
               k == 0 ? scenario::LineMarking::solid : scenario::LineMarking::dashed};
    l.left = {road.line(d + kLaneWidth / 2, kSpacing),
              k == lanes - 1 ? scenario::LineMarking::solid : scenario::LineMarking::dashed};
    if (k > 0)
        l.adjacent_right = scenario::Adjacent{k, scenario::DrivingDirection::same};
    if (k + 1 < lanes)
        l.adjacent_left = scenario::Adjacent{k + 2, scenario::DrivingDirection::same};
    l.types = {scenario::LaneletType::highway};
    l.user_one_way = {scenario::RoadUser::vehicle};
    l.traffic_sign_refs = {kSpeedSignId};
    return l;
}

/// SUMO's plain network: two dead-end nodes and one edge along the middle line (spreadType
/// center: the lanes lie symmetrically about it, as the lanelets do).
void plain_network(const Road& road, int lanes, double speed, ScenarioDraft& d) {
    const Vec2 a = road.centre(0.0), b = road.centre(road.length);
    d.nodes_xml = "<nodes>\n  <node id=\"start\" x=\"" + xml_number(a.x) + "\" y=\"" +
                  xml_number(a.y) + "\" type=\"dead_end\"/>\n  <node id=\"end\" x=\"" +
                  xml_number(b.x) + "\" y=\"" + xml_number(b.y) +
                  "\" type=\"dead_end\"/>\n</nodes>\n";
    std::string shape;
    for (const Vec2& p : road.line(0.0, 5.0))
        shape += (shape.empty() ? "" : " ") + xml_number(p.x) + "," + xml_number(p.y);
    d.edges_xml = "<edges>\n  <edge id=\"road\" from=\"start\" to=\"end\" numLanes=\"" +
                  std::to_string(lanes) + "\" speed=\"" + xml_number(speed) + "\" width=\"" +
                  xml_number(kLaneWidth) + "\" spreadType=\"center\" shape=\"" + shape +
                  "\"/>\n</edges>\n";
}

/// Cars (and a few trucks) entering at the start on random lanes, Poisson arrivals at the
/// density's flow, drivers drawn within CommonRoad's interactive defaults.
/// The slow vehicle of the overtake template: on the ego's lane, ahead of it when the ego enters.
struct Leader {
    double pos = 0.0, speed = 0.0;
};

void traffic(Draw& r, int lanes, double speed, double density, double duration_s,
             const std::optional<Leader>& leader, ScenarioDraft& d) {
    std::string out = "<routes>\n" + vehicle_types(r);
    out += "  <route id=\"through\" edges=\"road\"/>\n";
    // The slow leader enters just before the ego, where it is, and keeps its speed; its vehicle
    // goes where its departure falls (SUMO ignores vehicles listed out of departure order).
    const double leader_depart = (d.presimulation_steps - 5) * d.dt;
    bool leader_written = !leader;
    if (leader) {
        out +=
            "  <vType id=\"slow\" vClass=\"truck\" length=\"7.5\" width=\"2.5\" minGap=\"3\" "
            "accel=\"1.0\" decel=\"4.0\" sigma=\"0\" speedFactor=\"1\" maxSpeed=\"" +
            xml_number(leader->speed) +
            "\" lcStrategic=\"0\" lcSpeedGain=\"0\" lcKeepRight=\"0\"/>\n";
    }
    auto write_leader = [&] {
        out += "  <vehicle id=\"leader\" type=\"slow\" route=\"through\" depart=\"" +
               xml_number(leader_depart) + "\" departLane=\"0\" departPos=\"" +
               xml_number(leader->pos) + "\" departSpeed=\"" + xml_number(leader->speed) + "\"/>\n";
        leader_written = true;
    };
    // Flow = density x speed per lane (vehicles per second), drawn as exponential gaps.
    const double rate = lanes * density / 1000.0 * 0.8 * speed;
    double t = 0.0;
    int n = 0;
    while (true) {
        t += -std::log(1.0 - r.uniform(0.0, 1.0)) / rate;
        if (!leader_written && t >= leader_depart)
            write_leader();
        if (t >= duration_s)
            break;
        const bool truck = r.uniform(0.0, 1.0) < 0.1;
        out += "  <vehicle id=\"" + std::to_string(n++) + "\" type=\"" + (truck ? "truck" : "car") +
               "\" route=\"through\" depart=\"" + xml_number(t) +
               "\" departLane=\"random\" departPos=\"base\" departSpeed=\"desired\"/>\n";
    }
    out += "</routes>\n";
    d.routes_xml = out;
    d.drawn.vehicles = n;
}

/// What a template draws: the road, its traffic, the ego's start and its goal.
struct Layout {
    int lanes = 2;
    Road road;
    double speed = 0.0, density = 0.0;
    double s0 = 60.0, v0 = 0.0;
    double goal_s = 0.0, goal_length = 30.0;
    int goal_lane = 0;
    int first = 0, last = 0;  ///< goal window, steps
    std::optional<Leader> leader;
    std::vector<std::string> tags;
};

Road draw_road(Draw& r, double min_length, double max_length) {
    Road road;
    road.length = r.uniform(min_length, max_length);
    road.straight1 = r.uniform(0.15, 0.35) * road.length;
    road.arc = r.uniform(0.2, 0.4) * road.length;
    if (r.uniform(0.0, 1.0) < 0.7)
        road.radius = r.uniform(400.0, 2000.0) * (r.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0);
    return road;
}

/// Highway: the ego on the right lane near the start, the goal on the left lane far enough on for
/// the lane changes, within a window a driver at 60 to 110 % of the limit meets.
Layout highway(Draw& r, double dt) {
    Layout l;
    l.lanes = r.integer(2, 4);
    l.road = draw_road(r, 500.0, 900.0);
    l.speed = draw_limit(r);
    l.density = r.uniform(8.0, 25.0);
    l.v0 = r.uniform(0.6, 0.9) * l.speed;
    l.goal_s = r.uniform(0.55, 0.8) * l.road.length;
    l.goal_lane = l.lanes - 1;
    const double travel = l.goal_s - l.s0;
    l.first = static_cast<int>(std::ceil(travel / (1.1 * l.speed) / dt));
    l.last = static_cast<int>(std::floor((travel + l.goal_length) / (0.6 * l.speed) / dt));
    l.tags = {"interstate", "multi_lane", "parallel_lanes", "lane_change"};
    return l;
}

/// Overtake: a slow truck (40 to 60 % of the limit) 30 to 60 m ahead on the ego's lane, the goal
/// on that lane, due before the ego could get there behind the truck.
Layout overtake(Draw& r, double dt) {
    Layout l;
    l.lanes = r.integer(2, 3);
    l.road = draw_road(r, 600.0, 900.0);
    l.speed = draw_limit(r);
    l.density = r.uniform(4.0, 10.0);
    const double slow = r.uniform(0.4, 0.6) * l.speed;
    l.leader = Leader{l.s0 + r.uniform(30.0, 60.0), slow};
    l.v0 = slow + r.uniform(0.1, 0.3) * (l.speed - slow);
    l.goal_s = r.uniform(0.65, 0.85) * l.road.length;
    l.goal_lane = 0;
    const double travel = l.goal_s - l.s0;
    l.first = static_cast<int>(std::ceil(travel / (1.1 * l.speed) / dt));
    // Behind the truck the ego's box would enter the goal about when the truck's does, plus the
    // gap: the window closes well before that.
    const double behind = (l.goal_s - (l.leader->pos - 7.5 - 8.0) + 2.5) / slow;
    l.last = std::max(l.first + 20, static_cast<int>(std::floor(0.8 * behind / dt)));
    l.tags = {"interstate", "multi_lane", "parallel_lanes", "lane_change", "slow_vehicle"};
    return l;
}

}  // namespace

ScenarioDraft draft_carriageway(ScenarioTemplate t, std::uint64_t seed) {
    Draw r(seed);
    ScenarioDraft d;
    d.id = generated_id(t, seed);
    d.seed = seed;
    d.dt = 0.1;
    const Layout l = t == ScenarioTemplate::overtake ? overtake(r, d.dt) : highway(r, d.dt);
    const Road& road = l.road;
    const int lanes = l.lanes;
    d.presimulation_steps = static_cast<int>(std::ceil(1.2 * l.s0 / l.speed / d.dt)) + 50;
    d.simulation_steps = l.last + 10;
    d.drawn = {lanes,   road.length, std::abs(road.radius), l.speed, l.density, 0, l.v0, l.goal_s,
               l.first, l.last};

    scenario::ScenarioData data;
    data.meta = generated_meta(t, seed, d.dt);
    data.meta.tags = l.tags;
    for (int k = 0; k < lanes; ++k)
        data.lanelets.push_back(lanelet(road, k, lanes));
    scenario::TrafficSign sign;
    sign.id = kSpeedSignId;
    sign.elements = {{"274", {xml_number(l.speed)}}};
    sign.position = road.at(1.0, lane_offset(0, lanes) - kLaneWidth);
    data.traffic_signs.push_back(sign);

    scenario::PlanningProblem p;
    p.id = 1;
    p.initial_state =
        scenario::exact_state(road.at(l.s0, lane_offset(0, lanes)), road.heading(l.s0), l.v0, 0);
    p.initial_state.acceleration.reset();
    p.initial_state.yaw_rate = scenario::RealRange::of(0.0);
    p.initial_state.slip_angle = scenario::RealRange::of(0.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(l.first, l.last);
    const double mid = l.goal_s + l.goal_length / 2;
    // Narrower than the lane, so that the goal lies on that lane only.
    g.position = scenario::GoalRegion{
        {},
        {scenario::Rectangle{l.goal_length, kLaneWidth - 1.0,
                             road.at(mid, lane_offset(l.goal_lane, lanes)), road.heading(mid)}},
        {}};
    p.goal_states.push_back(g);
    data.planning_problems.push_back(std::move(p));
    d.scenario = scenario::Scenario::create(std::move(data), d.id);

    d.ego_lane = "road_0";
    d.ego_lane_pos_m = l.s0;
    d.neighbour_lanes = {"road_1"};
    plain_network(road, lanes, l.speed, d);
    traffic(r, lanes, l.speed, l.density, (d.presimulation_steps + d.simulation_steps) * d.dt,
            l.leader, d);
    return d;
}

}  // namespace frenetix::sim
