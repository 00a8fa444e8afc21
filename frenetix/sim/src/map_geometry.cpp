// Geometry of the lanelet-to-SUMO conversion: node outlines through lane ends, and where a point
// or a polyline lies against a lane's centre line.
#include "map_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>

namespace frenetix::sim {

void append_line(std::vector<Vec2>& out, const std::vector<Vec2>& line) {
    for (const Vec2& p : line) {
        if (out.empty() || distance(out.back(), p) > 1e-6)
            out.push_back(p);
    }
}

Vec2 centre_of(const std::vector<Segment>& segments) {
    Vec2 c{};
    for (const auto& s : segments)
        c = c + 0.5 * (s.a + s.b);
    return segments.empty() ? c : (1.0 / static_cast<double>(segments.size())) * c;
}

namespace {

/// The distinct points (1 cm apart) in their order along the line through the two farthest apart,
/// then back to the second.
std::vector<Vec2> along_section(const std::vector<Vec2>& pts) {
    std::size_t bi = 0, bj = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        for (std::size_t j = i + 1; j < pts.size(); ++j) {
            if (distance(pts[i], pts[j]) > best) {
                best = distance(pts[i], pts[j]);
                bi = i;
                bj = j;
            }
        }
    }
    const Vec2 a = pts[bi], axis = pts[bj] - pts[bi];
    std::vector<std::pair<double, Vec2>> placed;
    for (const Vec2& p : pts)
        placed.emplace_back(dot(p - a, axis), p);
    std::stable_sort(placed.begin(), placed.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Vec2> out;
    for (const auto& item : placed) {
        const Vec2 p = item.second;
        if (std::none_of(out.begin(), out.end(), [p](Vec2 q) { return distance(p, q) < 1e-2; }))
            out.push_back(p);
    }
    // And back again: netconvert closes an outline from its last point to its first, and that
    // chord would cut the lanes where the cross-section is not straight.
    for (std::size_t i = out.size() - 1; i-- > 1;)
        out.push_back(out[i]);
    return out;
}

/// The lane's outline at segment `s`: its body, or the segment moved 10 m away from the node
/// (to its right).
std::vector<Vec2> lane_body(const Segment& s) {
    if (s.body.size() >= 3)
        return s.body;
    const Vec2 ab = s.b - s.a;
    const double len = norm(ab);
    if (len < 1e-6)
        return {};
    const Vec2 out{ab.y / len, -ab.x / len};
    return {s.a, s.b, s.b + 10.0 * out, s.a + 10.0 * out};
}

/// An outline with its bounding box.
struct Body {
    std::vector<Vec2> ring;
    Vec2 lo{}, hi{};
};

/// Inside `b` by more than 5 cm: a chord along a lane's end or bound does not cross it.
bool deep_inside(Vec2 x, const Body& b) {
    constexpr double kMargin = 0.05;
    if (b.ring.size() < 3 || x.x < b.lo.x || x.y < b.lo.y || x.x > b.hi.x || x.y > b.hi.y ||
        !point_in_polygon(x, b.ring, 0.0))
        return false;
    for (std::size_t i = 0, j = b.ring.size() - 1; i < b.ring.size(); j = i++) {
        if (distance_to_segment(x, b.ring[i], b.ring[j]) <= kMargin)
            return false;
    }
    return true;
}

/// How many of the chords joining consecutive segments of the outline (segment i's b to
/// segment i + 1's a) pass over a lane, sampled every 0.5 m.
int cut_lanes(const std::vector<Segment>& order, const std::vector<Body>& bodies) {
    int cuts = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Vec2 p = order[i].b, q = order[(i + 1) % order.size()].a;
        const int samples = std::max(2, static_cast<int>(distance(p, q) / 0.5));
        bool cut = false;
        for (int k = 1; k < samples && !cut; ++k) {
            const Vec2 x = p + (static_cast<double>(k) / samples) * (q - p);
            cut = std::any_of(bodies.begin(), bodies.end(),
                              [x](const Body& b) { return deep_inside(x, b); });
        }
        cuts += cut ? 1 : 0;
    }
    return cuts;
}

/// Reorders the outline's segments (swapping neighbours, the swap that cuts fewest lanes first,
/// while that is fewer) so that
/// no chord between them passes over a lane: around an elongated junction whose lanes end
/// staggered the angles around its centre can put a lane end after one that lies behind it
/// (ITA_Scicli-2: the outline ran from the opposite lane's start, 11 m behind a lane's end,
/// across that lane, and netconvert cut 12 m of it).
void untangle(std::vector<Segment>& order) {
    std::vector<Body> bodies;
    for (const auto& s : order) {
        Body b{lane_body(s), {}, {}};
        if (!b.ring.empty()) {
            b.lo = b.hi = b.ring.front();
            for (const Vec2 p : b.ring) {
                b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y)};
                b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y)};
            }
        }
        bodies.push_back(std::move(b));
    }
    int cuts = cut_lanes(order, bodies);
    const std::size_t n = order.size();
    // Steepest descent: the swap that cuts fewest, while that is fewer than now.
    for (std::size_t pass = 0; pass < n && cuts > 0; ++pass) {
        std::size_t best = n;
        int fewest = cuts;
        for (std::size_t i = 0; i < n; ++i) {
            std::swap(order[i], order[(i + 1) % n]);
            if (const int now = cut_lanes(order, bodies); now < fewest) {
                fewest = now;
                best = i;
            }
            std::swap(order[i], order[(i + 1) % n]);
        }
        if (best == n)
            break;
        std::swap(order[best], order[(best + 1) % n]);
        cuts = fewest;
    }
}

}  // namespace

std::vector<Vec2> node_shape(const std::vector<Segment>& segments, bool junction) {
    std::vector<Vec2> ends;
    for (const auto& s : segments)
        ends.insert(ends.end(), {s.a, s.b});
    if (!junction)
        return along_section(ends);
    const Vec2 c = centre_of(segments);
    std::vector<std::pair<double, Segment>> placed;
    for (const auto& s : segments) {
        const Vec2 m = 0.5 * (s.a + s.b) - c;
        // Each segment as given, the junction on its left: not by the angles of its ends around
        // the centre, which turn the wrong way round for a lane pointing at the centre (then the
        // chord from the neighbouring end cuts across it: ESP_Berga-10 lost 2.3 m of a lane).
        placed.emplace_back(std::atan2(m.y, m.x), s);
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Segment> order;
    for (const auto& p : placed)
        order.push_back(p.second);
    untangle(order);
    std::vector<Vec2> ring;
    for (const auto& s : order)
        append_line(ring, {s.a, s.b});
    while (ring.size() > 1 && distance(ring.front(), ring.back()) < 1e-2)
        ring.pop_back();
    std::vector<Vec2> distinct;
    for (const Vec2& p : ring) {
        if (distinct.empty() || distance(distinct.back(), p) >= 1e-2)
            distinct.push_back(p);
    }
    if (distinct.size() < 3)
        return along_section(ends);
    double perimeter = 0.0;
    for (std::size_t i = 0; i < distinct.size(); ++i)
        perimeter += distance(distinct[i], distinct[(i + 1) % distinct.size()]);
    // Thinner than 2 cm on average: a line, which netconvert takes as a cross-section.
    if (std::abs(signed_area(distinct)) < 0.01 * perimeter)
        return along_section(ends);
    return distinct;
}

LinePlace place_on(const std::vector<Vec2>& line, Vec2 p) {
    LinePlace best{0.0, 0.0, 0.0, std::numeric_limits<double>::infinity()};
    double s0 = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double len = norm(ab);
        if (len <= 0.0)
            continue;
        const double t = std::clamp(dot(p - a, ab) / (len * len), 0.0, 1.0);
        const Vec2 q = a + t * ab;
        const double d = distance(p, q);
        if (d < best.distance) {
            const double side = cross(ab, p - a) >= 0.0 ? 1.0 : -1.0;
            best = {s0 + t * len, side * d, std::atan2(ab.y, ab.x), d};
        }
        s0 += len;
    }
    return best;
}

double hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    double worst = 0.0;
    for (const Vec2& p : a)
        worst = std::max(worst, place_on(b, p).distance);
    for (const Vec2& p : b)
        worst = std::max(worst, place_on(a, p).distance);
    return worst;
}

std::vector<Vec2> merge_close_vertices(const std::vector<Vec2>& line, double gap) {
    if (line.size() < 3)
        return line;
    std::vector<Vec2> out = {line.front()};
    for (std::size_t i = 1; i < line.size(); ++i) {
        if (distance(out.back(), line[i]) >= gap || (out.size() == 1 && i + 1 == line.size()))
            out.push_back(line[i]);  // far enough, or the two ends of a line shorter than gap
        else
            out.back() = 0.5 * (out.back() + line[i]);
    }
    return out;
}

}  // namespace frenetix::sim
