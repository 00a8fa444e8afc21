#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>
#include <frenetix/curvilinear/line_optimiser.hpp>
#include <frenetix/curvilinear/reference_path.hpp>

namespace frenetix::curvilinear {

ReferencePathConfig ReferencePathConfig::from_config(ConfigNode node) {
    ReferencePathConfig c;
    c.spacing_m = node.real_in("spacing_m", 0.05, 5.0);
    c.control_spacing_m = node.real_in("control_spacing_m", 0.2, 20.0);
    c.lane_change_length_m = node.real_in("lane_change_length_m", 1.0, 500.0);
    c.extension_m = node.real_in("extension_m", 0.0, 1000.0);
    c.line = LineOptimiserConfig::from_config(node.child("line_optimiser"));
    node.finish();
    if (c.control_spacing_m < c.spacing_m) {
        node.fail("control_spacing_m", "must not be smaller than spacing_m");
    }
    return c;
}

namespace {

std::vector<double> cumulative(const std::vector<Vec2>& p) {
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t i = 1; i < p.size(); ++i)
        s[i] = s[i - 1] + distance(p[i - 1], p[i]);
    return s;
}

/// Point at arc length t along the polyline (clamped).
Vec2 point_at(const std::vector<Vec2>& p, const std::vector<double>& s, double t) {
    if (t <= 0.0)
        return p.front();
    if (t >= s.back())
        return p.back();
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - s.begin()) - 1;
    const double u = (t - s[i]) / (s[i + 1] - s[i]);
    return p[i] + u * (p[i + 1] - p[i]);
}

std::vector<Vec2> deduplicate(const std::vector<Vec2>& in) {
    std::vector<Vec2> out;
    for (const Vec2 p : in) {
        if (out.empty() || distance(out.back(), p) > 1e-3)
            out.push_back(p);
    }
    return out;
}

/// Quintic smooth step: 0 -> 1 with zero first and second derivative at both ends, so a blend
/// between two centre lines adds no curvature jump.
double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

/// One longitudinal section of the route: a lanelet and the neighbours it changes to.
std::vector<Vec2> section_line(const scenario::Scenario& s, const std::vector<int>& lanes,
                               double change_length) {
    if (lanes.size() == 1)
        return s.find_lanelet(lanes[0])->center;
    std::vector<std::vector<Vec2>> lines;
    std::vector<std::vector<double>> cum;
    double mean_length = 0.0;
    for (int id : lanes) {
        lines.push_back(deduplicate(s.find_lanelet(id)->center));
        cum.push_back(cumulative(lines.back()));
        mean_length += cum.back().back();
    }
    mean_length /= static_cast<double>(lanes.size());
    const std::size_t k = lanes.size() - 1;  // lane changes in this section
    // Width of one change in the normalised parameter, at most 90 % of its share of the section.
    const double width = std::min(change_length / mean_length, 0.9 / static_cast<double>(k));
    const int n = std::max(20, static_cast<int>(std::ceil(mean_length / 0.25)));
    std::vector<Vec2> out;
    for (int i = 0; i <= n; ++i) {
        const double u = static_cast<double>(i) / n;
        double w = 0.0;  // 0..k: how far across the sequence of lanes we are
        for (std::size_t j = 0; j < k; ++j) {
            const double centre = (static_cast<double>(j) + 0.5) / static_cast<double>(k);
            w += smoothstep((u - centre + 0.5 * width) / width);
        }
        const std::size_t j = std::min(static_cast<std::size_t>(w), k - 1);
        const double frac = w - static_cast<double>(j);
        const Vec2 a = point_at(lines[j], cum[j], u * cum[j].back());
        const Vec2 b = point_at(lines[j + 1], cum[j + 1], u * cum[j + 1].back());
        out.push_back((1.0 - frac) * a + frac * b);
    }
    return out;
}

/// Uniform cubic B-spline segment i (control points q[i..i+3]) at t in [0, 1].
Vec2 bspline(const std::vector<Vec2>& q, std::size_t i, double t) {
    const double t2 = t * t, t3 = t2 * t, it = 1.0 - t;
    const double b0 = it * it * it / 6.0;
    const double b1 = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
    const double b2 = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
    const double b3 = t3 / 6.0;
    return b0 * q[i] + b1 * q[i + 1] + b2 * q[i + 2] + b3 * q[i + 3];
}

}  // namespace

std::vector<Vec2> smooth_path(const std::vector<Vec2>& polyline, const ReferencePathConfig& c) {
    const std::vector<Vec2> p = deduplicate(polyline);
    const std::vector<double> s = p.size() > 1 ? cumulative(p) : std::vector<double>{0.0};
    if (p.size() < 2 || s.back() < 1.0) {
        throw std::invalid_argument("reference path shorter than 1 m");
    }
    // Control polygon: equal arc-length steps of at most control_spacing_m.
    const int n = std::max(2, static_cast<int>(std::ceil(s.back() / c.control_spacing_m)));
    const double h = s.back() / n;
    std::vector<Vec2> ctrl;
    for (int i = 0; i <= n; ++i)
        ctrl.push_back(point_at(p, s, h * i));
    // Straight extensions along the end directions (measured over ~ 2 control steps so that a
    // final short wiggle does not set the direction).
    auto dir = [](Vec2 a, Vec2 b) { return (1.0 / distance(a, b)) * (b - a); };
    const Vec2 d0 = dir(point_at(p, s, 0.0), point_at(p, s, std::min(2.0 * h, s.back())));
    const Vec2 d1 =
        dir(point_at(p, s, std::max(0.0, s.back() - 2.0 * h)), point_at(p, s, s.back()));
    const int ext =
        static_cast<int>(std::ceil(c.extension_m / h)) + 2;  // +2: the spline ends early
    std::vector<Vec2> q;
    for (int i = ext; i >= 1; --i)
        q.push_back(ctrl.front() - (h * i) * d0);
    q.insert(q.end(), ctrl.begin(), ctrl.end());
    for (int i = 1; i <= ext; ++i)
        q.push_back(ctrl.back() + (h * i) * d1);

    // Dense evaluation, then equal arc-length resampling at spacing_m.
    const std::size_t spans = q.size() - 3;
    constexpr int kDense = 16;
    std::vector<Vec2> dense;
    std::vector<double> param;
    for (std::size_t i = 0; i < spans; ++i) {
        for (int k = 0; k < kDense; ++k) {
            dense.push_back(bspline(q, i, static_cast<double>(k) / kDense));
            param.push_back(static_cast<double>(i) + static_cast<double>(k) / kDense);
        }
    }
    dense.push_back(bspline(q, spans - 1, 1.0));
    param.push_back(static_cast<double>(spans));
    const std::vector<double> ds = cumulative(dense);
    const int m = std::max(2, static_cast<int>(std::round(ds.back() / c.spacing_m)));
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(m) + 1);
    std::size_t j = 0;
    for (int i = 0; i <= m; ++i) {
        const double target = ds.back() * i / m;
        while (j + 2 < ds.size() && ds[j + 1] < target)
            ++j;
        const double u = std::clamp((target - ds[j]) / (ds[j + 1] - ds[j]), 0.0, 1.0);
        const double t = param[j] + u * (param[j + 1] - param[j]);
        const auto span = std::min(static_cast<std::size_t>(t), spans - 1);
        out.push_back(bspline(q, span, t - static_cast<double>(span)));
    }
    return out;
}

std::vector<Vec2> join_centre_lines(const scenario::Scenario& s, const Route& route,
                                    const ReferencePathConfig& c) {
    if (!route.found || route.lanelets.empty()) {
        throw std::invalid_argument("no route to build a reference path from");
    }
    std::vector<Vec2> joined;
    auto append = [&](const std::vector<Vec2>& line) {
        for (const Vec2 p : line) {
            if (joined.empty() || distance(joined.back(), p) > 1e-3)
                joined.push_back(p);
        }
    };
    for (int id : route.lead_in)
        append(s.find_lanelet(id)->center);
    std::vector<int> section{route.lanelets[0]};
    auto flush = [&] {
        append(section_line(s, section, c.lane_change_length_m));
        section.clear();
    };
    for (std::size_t i = 1; i < route.lanelets.size(); ++i) {
        if (route.steps[i] == Step::successor)
            flush();
        section.push_back(route.lanelets[i]);
    }
    flush();
    for (int id : route.run_out)
        append(s.find_lanelet(id)->center);
    return joined;
}

std::vector<double> lateral_room(std::span<const Vec2> path, std::span<const Vec2> normals,
                                 const std::vector<std::vector<Vec2>>& area, double side,
                                 double reach) {
    // Marching outwards in 5 cm steps until the point leaves every polygon of the area.
    constexpr double kStep = 0.05;
    std::vector<double> room(path.size(), 0.0);
    auto inside = [&](Vec2 q) {
        return std::any_of(area.begin(), area.end(), [&](const std::vector<Vec2>& ring) {
            return point_in_polygon(q, ring);
        });
    };
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (!inside(path[i]))
            continue;
        double t = 0.0;
        while (t + kStep <= reach && inside(path[i] + (side * (t + kStep)) * normals[i]))
            t += kStep;
        room[i] = t;
    }
    return room;
}

std::vector<Vec2> build_reference_path(const scenario::Scenario& s, const Route& route,
                                       const ReferencePathConfig& c, LineOptimiserReport* report) {
    std::vector<Vec2> path = smooth_path(join_centre_lines(s, route, c), c);
    if (!c.corner_line || c.line.trigger_curvature <= 0.0)
        return path;
    bool tight = false;
    for (std::size_t i = 1; i + 1 < path.size() && !tight; ++i)
        tight = std::abs(menger_curvature(path[i - 1], path[i], path[i + 1])) >
                c.line.trigger_curvature;
    if (!tight)
        return path;
    // The room is the route's own lanelets: the line stays in the lane it drives.
    std::vector<std::vector<Vec2>> area;
    for (const auto* ids : {&route.lead_in, &route.lanelets, &route.run_out}) {
        for (int id : *ids) {
            if (const auto* l = s.find_lanelet(id))
                area.push_back(lanelet_polygon(*l));
        }
    }
    const std::vector<Vec2> normals = left_normals(path);
    constexpr double kReach = 6.0;  // m: wider lanes than this do not matter for a corner
    const auto left = lateral_room(path, normals, area, 1.0, kReach);
    const auto right = lateral_room(path, normals, area, -1.0, kReach);
    return optimise_line(path, c.spacing_m, left, right, c.line, report);
}

}  // namespace frenetix::curvilinear
