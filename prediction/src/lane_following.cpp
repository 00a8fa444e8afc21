#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>
#include <frenetix/prediction/lane_following.hpp>
#include <frenetix/scenario/shape.hpp>

namespace frenetix::prediction {

namespace {

constexpr std::size_t kMaxPaths = 8;

/// Where a point lies along a polyline: arc length and signed offset (left positive) of its
/// nearest point, and the polyline's heading there.
struct Along {
    double s = 0.0, d = 0.0, heading = 0.0, distance = std::numeric_limits<double>::infinity();
};

Along project(const std::vector<Vec2>& line, Vec2 p) {
    Along best;
    double s0 = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double len = norm(ab);
        if (len <= 0.0)
            continue;
        const double t = std::clamp(dot(p - a, ab) / (len * len), 0.0, 1.0);
        const double dist = distance(p, a + t * ab);
        if (dist < best.distance) {
            const double side = cross(ab, p - a) >= 0.0 ? 1.0 : -1.0;
            best = {s0 + t * len, side * dist, std::atan2(ab.y, ab.x), dist};
        }
        s0 += len;
    }
    return best;
}

/// The point at arc length s (clamped to the ends) and the heading there.
std::pair<Vec2, double> at_arc(const std::vector<Vec2>& line, double s) {
    double s0 = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 ab = line[i + 1] - line[i];
        const double len = norm(ab);
        if (len <= 0.0)
            continue;
        if (s <= s0 + len || i + 2 == line.size()) {
            const double t = std::clamp((s - s0) / len, 0.0, 1.0);
            return {line[i] + t * ab, std::atan2(ab.y, ab.x)};
        }
        s0 += len;
    }
    return {line.empty() ? Vec2{} : line.front(), 0.0};
}

/// `line` from arc length `s` on.
std::vector<Vec2> from_arc(const std::vector<Vec2>& line, double s) {
    std::vector<Vec2> out{at_arc(line, s).first};
    double s0 = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        s0 += norm(line[i + 1] - line[i]);
        if (s0 > s)
            out.push_back(line[i + 1]);
    }
    return out;
}

/// Whether a vehicle at speed `v` can drive `line` (from its start): where a bend is sharper
/// than 3 m/s^2 of lateral acceleration allows at v (the heading's change over 5 m), it can
/// brake to that bend's speed by 4 m/s^2 before it. A car at 13 m/s on the main road does not
/// take the 10 m turn 15 m ahead (it would need 4.3 m/s^2 to slow to 5.5 m/s).
bool drivable_at(const std::vector<Vec2>& line, double v) {
    constexpr double kLateral = 3.0, kBrake = 4.0, kWindow = 5.0;
    const double length = polyline_length(line);
    for (double s = 0.0; s + kWindow <= length; s += 1.0) {
        const double turn =
            std::abs(wrap_to_pi(at_arc(line, s + kWindow).second - at_arc(line, s).second));
        const double kappa = turn / kWindow;
        if (kappa <= 1e-6 || v * v * kappa <= kLateral)
            continue;
        const double v_bend = std::sqrt(kLateral / kappa);
        if (v * v - v_bend * v_bend > 2.0 * kBrake * s)
            return false;
    }
    return true;
}

}  // namespace

LaneGraph::LaneGraph(const scenario::Scenario& s) {
    std::map<int, std::size_t> index;
    for (const auto& l : s.lanelets()) {
        index[l.id] = lanes_.size();
        Lane lane;
        lane.id = l.id;
        lane.centre = l.center;
        lane.ring = l.left.points;
        lane.ring.insert(lane.ring.end(), l.right.points.rbegin(), l.right.points.rend());
        lane.lo = lane.hi = lane.ring.front();
        for (const Vec2 p : lane.ring) {
            lane.lo = {std::min(lane.lo.x, p.x), std::min(lane.lo.y, p.y)};
            lane.hi = {std::max(lane.hi.x, p.x), std::max(lane.hi.y, p.y)};
        }
        lanes_.push_back(std::move(lane));
    }
    for (const auto& l : s.lanelets()) {
        auto next = l.successors;
        std::sort(next.begin(), next.end());
        for (const int n : next)
            if (const auto it = index.find(n); it != index.end())
                lanes_[index.at(l.id)].next.push_back(it->second);
    }
}

std::vector<std::vector<Vec2>> LaneGraph::paths(std::size_t i, double s, double reach) const {
    struct Open {
        std::vector<Vec2> line;
        std::size_t last;
        double length;
    };
    std::vector<Open> open{{from_arc(lanes_[i].centre, s), i, 0.0}};
    open.front().length = polyline_length(open.front().line);
    std::vector<std::vector<Vec2>> done;
    while (!open.empty()) {
        Open o = std::move(open.front());
        open.erase(open.begin());
        const auto& next = lanes_[o.last].next;
        if (o.length >= reach || next.empty() || done.size() + open.size() + 1 >= kMaxPaths) {
            done.push_back(std::move(o.line));
            continue;
        }
        for (const std::size_t n : next) {
            if (done.size() + open.size() >= kMaxPaths)
                break;
            Open branch{o.line, n, o.length + polyline_length(lanes_[n].centre)};
            const auto& c = lanes_[n].centre;
            branch.line.insert(branch.line.end(), c.begin() + (c.size() > 1 ? 1 : 0), c.end());
            open.push_back(std::move(branch));
        }
    }
    return done;
}

std::vector<scenario::Occupancy> LaneGraph::predict(const scenario::Obstacle& o, double dt,
                                                    int first_step, int steps,
                                                    const PredictionConfig& config) const {
    if (!o.initial_state || o.shape.empty())
        return {};
    const scenario::State& st = *o.initial_state;
    const Vec2 p = st.position;
    const double heading = st.orientation.value();
    // The lanelet under its centre heading its way, the smallest offset first (then by ID).
    std::size_t best = lanes_.size();
    Along at;
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        const Lane& l = lanes_[i];
        if (p.x < l.lo.x || p.y < l.lo.y || p.x > l.hi.x || p.y > l.hi.y ||
            !point_in_polygon(p, l.ring, 1e-9))
            continue;
        const Along a = project(l.centre, p);
        if (std::abs(wrap_to_pi(heading - a.heading)) < kPi / 3.0 &&
            (best == lanes_.size() || std::abs(a.d) < std::abs(at.d))) {
            best = i;
            at = a;
        }
    }
    if (best == lanes_.size())
        return {};
    const double v = st.velocity ? std::max(0.0, st.velocity->value()) : 0.0;
    const auto b = scenario::bounds_in_frame(o.shape, 0.0);
    const double length = b.max_x - b.min_x, width = b.max_y - b.min_y;
    const int from = std::max(first_step, st.time.start);
    const double horizon = (first_step + steps - st.time.start) * dt;
    auto lines = paths(best, at.s, v * horizon + length);
    // Only the paths it can drive at its speed (at least one: the first).
    std::vector<std::vector<Vec2>> drivable;
    for (auto& line : lines)
        if (drivable_at(line, v))
            drivable.push_back(std::move(line));
    if (!drivable.empty())
        lines = std::move(drivable);
    else
        lines.resize(1);
    std::vector<scenario::Occupancy> out;
    for (int k = from; k < first_step + steps; ++k) {
        const double t = (k - st.time.start) * dt, grow = config.inflation_per_s * t;
        scenario::Occupancy occ;
        occ.time = scenario::StepRange::of(k);
        // Its first second also straight on as it heads now: a lane change under way.
        if (t <= 1.0 + 1e-9) {
            occ.shape.push_back(scenario::Rectangle{
                length + grow, width + grow + config.lateral_margin,
                p + (v * t) * Vec2{std::cos(heading), std::sin(heading)}, heading});
        }
        for (const auto& line : lines) {
            const auto [q, h] = at_arc(line, v * t);
            const Vec2 centre = q + at.d * Vec2{-std::sin(h), std::cos(h)};
            occ.shape.push_back(scenario::Rectangle{
                length + grow, width + grow + config.lateral_margin, centre, h});
        }
        out.push_back(std::move(occ));
    }
    return out;
}

}  // namespace frenetix::prediction
