// Geometry of the lanelet-to-SUMO conversion: node outlines through lane ends, and where a point
// or a polyline lies against a lane's centre line.
#include "map_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

}  // namespace

std::vector<Vec2> node_shape(const std::vector<Segment>& segments, bool junction) {
    std::vector<Vec2> ends;
    for (const auto& s : segments)
        ends.insert(ends.end(), {s.a, s.b});
    if (!junction)
        return along_section(ends);
    const Vec2 c = centre_of(segments);
    struct Placed {
        double angle;
        Vec2 first, second;
    };
    std::vector<Placed> placed;
    for (const auto& s : segments) {
        const Vec2 m = 0.5 * (s.a + s.b) - c;
        // Each segment as given, the junction on its left: not by the angles of its ends around
        // the centre, which turn the wrong way round for a lane pointing at the centre (then the
        // chord from the neighbouring end cuts across it: ESP_Berga-10 lost 2.3 m of a lane).
        placed.push_back({std::atan2(m.y, m.x), s.a, s.b});
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const Placed& x, const Placed& y) { return x.angle < y.angle; });
    std::vector<Vec2> ring;
    for (const auto& p : placed)
        append_line(ring, {p.first, p.second});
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
