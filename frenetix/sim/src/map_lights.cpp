// CommonRoad's traffic lights as SUMO programs: which light each connection obeys and the
// phases netconvert writes into the network.
#include "map_lights.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>

#include <frenetix/sim/map_network.hpp>

#include "generator_draw.hpp"

namespace frenetix::sim {

namespace {

using scenario::TrafficLight;
using scenario::TrafficLightColor;
using scenario::TrafficLightDirection;

/// Whether a light facing `d` (none: every way) shows for a turn 'l', 's' or 'r'.
bool covers(const std::optional<TrafficLightDirection>& d, char turn) {
    if (!d)
        return true;
    switch (*d) {
        case TrafficLightDirection::right:
            return turn == 'r';
        case TrafficLightDirection::straight:
            return turn == 's';
        case TrafficLightDirection::left:
            return turn == 'l';
        case TrafficLightDirection::left_straight:
            return turn == 'l' || turn == 's';
        case TrafficLightDirection::straight_right:
            return turn == 's' || turn == 'r';
        case TrafficLightDirection::left_right:
            return turn == 'l' || turn == 'r';
        case TrafficLightDirection::all:
            return true;
    }
    return true;
}

int period_of(const TrafficLight& l) {
    int p = 0;
    for (const auto& e : l.cycle)
        p += e.duration;
    return std::max(p, 1);
}

char state_of(const TrafficLight* l, char turn, int step) {
    if (l == nullptr)
        return 'o';
    switch (l->color_at(step)) {
        case TrafficLightColor::green:
            return turn == 's' ? 'G' : 'g';
        case TrafficLightColor::yellow:
            return 'y';
        case TrafficLightColor::red:
            return 'r';
        case TrafficLightColor::red_yellow:
            return 'u';
        case TrafficLightColor::inactive:
            return 'O';
    }
    return 'O';
}

}  // namespace

int light_for(const scenario::Scenario& s, const scenario::Lanelet& from, char turn) {
    std::vector<int> refs = from.traffic_light_refs;
    if (from.stop_line)
        refs.insert(refs.end(), from.stop_line->traffic_light_refs.begin(),
                    from.stop_line->traffic_light_refs.end());
    int first = -1;
    std::set<int> seen;
    for (const int id : refs) {
        const TrafficLight* l = s.find_traffic_light(id);
        if (!seen.insert(id).second || l == nullptr || l->cycle.empty() ||
            l->active == std::optional<bool>{false})
            continue;
        if (covers(l->direction, turn))
            return id;
        if (first < 0)
            first = id;
    }
    return first;
}

char turn_of(const scenario::Scenario& s, const std::vector<int>& via) {
    if (via.empty())
        return 's';
    for (const auto& x : s.data().intersections) {
        for (const auto& in : x.incomings) {
            auto lists = [&](const std::vector<int>& v) {
                return std::find(v.begin(), v.end(), via.front()) != v.end();
            };
            if (lists(in.successors_left))
                return 'l';
            if (lists(in.successors_right))
                return 'r';
            if (lists(in.successors_straight))
                return 's';
        }
    }
    return 's';
}

bool signalled(const MapNetwork& n, int node) {
    return std::any_of(n.connections.begin(), n.connections.end(), [&](const MapConnection& c) {
        return c.light >= 0 && n.edges[static_cast<std::size_t>(c.from_edge)].to == node;
    });
}

std::string tll_xml(const MapNetwork& n, const scenario::Scenario& s, int step_at_start) {
    constexpr int kMaxSteps = 36000;
    std::string logics, links;
    for (std::size_t node = 0; node < n.nodes.size(); ++node) {
        if (!signalled(n, static_cast<int>(node)))
            continue;
        const std::string& id = n.nodes[node].id;
        std::vector<const MapConnection*> at;
        std::vector<const TrafficLight*> lights;
        int period = 1;
        for (const auto& c : n.connections) {
            if (n.edges[static_cast<std::size_t>(c.from_edge)].to != static_cast<int>(node))
                continue;
            links += "  <connection from=\"" + n.edges[static_cast<std::size_t>(c.from_edge)].id +
                     "\" to=\"" + n.edges[static_cast<std::size_t>(c.to_edge)].id +
                     "\" fromLane=\"" + std::to_string(c.from_lane) + "\" toLane=\"" +
                     std::to_string(c.to_lane) + "\" tl=\"" + id + "\" linkIndex=\"" +
                     std::to_string(at.size()) + "\"/>\n";
            at.push_back(&c);
            lights.push_back(c.light >= 0 ? s.find_traffic_light(c.light) : nullptr);
            if (lights.back() != nullptr)
                period = std::min(std::lcm(period, period_of(*lights.back())), kMaxSteps);
        }
        logics += "  <tlLogic id=\"" + id + "\" type=\"static\" programID=\"0\" offset=\"0\">\n";
        std::string state, previous;
        int run = 0;
        for (int k = 0; k <= period; ++k) {
            state.clear();
            for (std::size_t i = 0; k < period && i < at.size(); ++i)
                state += state_of(lights[i], at[i]->turn, step_at_start + k);
            if (k > 0 && state != previous) {
                logics += "    <phase duration=\"" + xml_number(run * s.dt()) + "\" state=\"" +
                          previous + "\"/>\n";
                run = 0;
            }
            previous = state;
            ++run;
        }
        logics += "  </tlLogic>\n";
    }
    if (logics.empty())
        return "";
    return "<tlLogics>\n" + logics + links + "</tlLogics>\n";
}

}  // namespace frenetix::sim
