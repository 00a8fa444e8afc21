#include "insertion_poses.hpp"

#include <cmath>

#include <tinyxml2.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/scenario/shape.hpp>

namespace frenetix::sim {

namespace {

/// The recorded state of `o` at `step` (its initial state when it has none then).
const scenario::State& state_at(const scenario::Obstacle& o, int step) {
    for (const auto& st : o.trajectory)
        if (st.time.start == step)
            return st;
    return *o.initial_state;
}

/// An obstacle's length and width (a car's 4.5 x 1.8 m without a shape).
std::pair<double, double> size_of(const scenario::Obstacle& o) {
    if (o.shape.empty())
        return {4.5, 1.8};
    const auto b = bounds_in_frame(o.shape, 0.0);
    return {b.max_x - b.min_x, b.max_y - b.min_y};
}

}  // namespace

std::map<std::string, FirstSeen> first_seen(const std::filesystem::path& fcd) {
    tinyxml2::XMLDocument doc;
    std::map<std::string, FirstSeen> out;
    if (doc.LoadFile(fcd.c_str()) != tinyxml2::XML_SUCCESS)
        return out;
    const auto* root = doc.FirstChildElement("fcd-export");
    for (const auto* t = root ? root->FirstChildElement("timestep") : nullptr; t;
         t = t->NextSiblingElement("timestep")) {
        for (const auto* v = t->FirstChildElement("vehicle"); v;
             v = v->NextSiblingElement("vehicle")) {
            const char* id = v->Attribute("id");
            if (id != nullptr && !out.contains(id))
                out[id] = {t->DoubleAttribute("time"), v->DoubleAttribute("x"),
                           v->DoubleAttribute("y"), v->DoubleAttribute("angle")};
        }
    }
    return out;
}

std::map<int, std::vector<std::pair<std::string, FirstSeen>>> fcd_at(
    const std::filesystem::path& fcd, const std::set<int>& steps, double dt) {
    tinyxml2::XMLDocument doc;
    std::map<int, std::vector<std::pair<std::string, FirstSeen>>> out;
    if (doc.LoadFile(fcd.c_str()) != tinyxml2::XML_SUCCESS)
        return out;
    const auto* root = doc.FirstChildElement("fcd-export");
    for (const auto* t = root ? root->FirstChildElement("timestep") : nullptr; t;
         t = t->NextSiblingElement("timestep")) {
        const int step = static_cast<int>(std::lround(t->DoubleAttribute("time") / dt));
        if (!steps.contains(step))
            continue;
        auto& at = out[step];
        for (const auto* v = t->FirstChildElement("vehicle"); v;
             v = v->NextSiblingElement("vehicle")) {
            if (const char* id = v->Attribute("id"))
                at.emplace_back(id,
                                FirstSeen{t->DoubleAttribute("time"), v->DoubleAttribute("x"),
                                          v->DoubleAttribute("y"), v->DoubleAttribute("angle")});
        }
    }
    return out;
}

bool overlaps_recorded(const FirstSeen& pose, const scenario::Obstacle& v,
                       const scenario::Obstacle& o, int step, double margin) {
    const auto [length, width] = size_of(v);
    const double theta = (90.0 - pose.angle) * kPi / 180.0;
    const Vec2 u{std::cos(theta), std::sin(theta)};
    const OrientedBox sumo(Vec2{pose.x, pose.y} - 0.5 * length * u, theta, length, width);
    const scenario::State& st = state_at(o, step);
    const auto [l, w] = size_of(o);
    const OrientedBox recorded(st.position, st.orientation.value(), l + 2.0 * margin,
                               w + 2.0 * margin);
    return sumo.overlaps(recorded);
}

InsertionError insertion_error(const scenario::Obstacle& o, const RecordedDeparture& d,
                               const std::map<std::string, FirstSeen>& seen, double dt) {
    InsertionError e;
    const auto it = seen.find(std::to_string(d.obstacle));
    if (it == seen.end() || std::abs(it->second.time - d.step * dt) > 1e-6)
        return e;
    e.present = true;
    const double theta = (90.0 - it->second.angle) * kPi / 180.0;
    const double half = 0.5 * size_of(o).first;
    const Vec2 centre =
        Vec2{it->second.x, it->second.y} - half * Vec2{std::cos(theta), std::sin(theta)};
    const scenario::State& recorded = state_at(o, d.step);
    e.position_m = distance(centre, recorded.position);
    e.heading_deg = std::abs(wrap_to_pi(theta - recorded.orientation.value())) * 180.0 / kPi;
    return e;
}

}  // namespace frenetix::sim
