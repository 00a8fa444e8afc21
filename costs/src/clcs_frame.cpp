#include "clcs_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace frenetix::costs {

namespace {

constexpr double kEps2 = 0.01;   // the checker's reference extension step
constexpr double kLimit = 20.0;  // default projection domain limit
constexpr double kEps = 0.1;     // margin kept to the nearest normal crossing

/// sqrt(x^2 + y^2) as Eigen's norm() computes it (std::hypot may round differently).
double eigen_norm(Vec2 a) {
    return std::sqrt(a.x * a.x + a.y * a.y);
}

Vec2 normalized(Vec2 a) {
    return (1.0 / eigen_norm(a)) * a;
}

std::vector<Vec2> extended(const std::vector<Vec2>& in) {
    if (in.size() < 3)
        throw std::invalid_argument("a curvilinear frame needs at least 3 points");
    const Vec2 t0 = normalized(in[0] - in[1]);
    const Vec2 t1 = normalized(in.back() - in[in.size() - 2]);
    std::vector<Vec2> out;
    out.reserve(in.size() + 5);
    out.push_back(in[0] + (3.0 * kEps2) * t0);
    out.push_back(in[0] + (2.0 * kEps2) * t0);
    out.push_back(in[0] + kEps2 * t0);
    out.insert(out.end(), in.begin(), in.end());
    out.push_back(in.back() + kEps2 * t1);
    out.push_back(in.back() + (2.0 * kEps2) * t1);
    return out;
}

/// numpy-style gradient over non-uniform abscissae as the checker's C++ util computes it
/// (one-sided at the ends).
std::vector<double> gradient_over(const std::vector<double>& v, const std::vector<double>& s) {
    const std::size_t n = v.size();
    std::vector<double> g(n);
    g[0] = (v[1] - v[0]) / (s[1] - s[0]);
    g[n - 1] = (v[n - 1] - v[n - 2]) / (s[n - 1] - s[n - 2]);
    for (std::size_t j = 1; j + 1 < n; ++j)
        g[j] = (v[j + 1] - v[j - 1]) / (s[j + 1] - s[j - 1]);
    return g;
}

/// Curvature at every vertex, rounded to 8 decimals (computeAndSetCurvature's default).
std::vector<double> vertex_curvature(const std::vector<Vec2>& p) {
    const std::size_t n = p.size();
    std::vector<double> s(n, 0.0), x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = p[i].x;
        y[i] = p[i].y;
        if (i > 0) {
            const double dx = x[i] - x[i - 1], dy = y[i] - y[i - 1];
            s[i] = s[i - 1] + std::sqrt(dx * dx + dy * dy);
        }
    }
    const auto xd = gradient_over(x, s), yd = gradient_over(y, s);
    const auto xdd = gradient_over(xd, s), ydd = gradient_over(yd, s);
    std::vector<double> k(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double c =
            (xd[i] * ydd[i] - xdd[i] * yd[i]) / std::pow(xd[i] * xd[i] + yd[i] * yd[i], 1.5);
        k[i] = std::round(c * 1e8) / 1e8;
    }
    return k;
}

/// The intersection of the lines through a-b and c-d (nullopt when nearly parallel, with the
/// checker's threshold on the unnormalised determinant).
std::optional<Vec2> line_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double det = (a.x - b.x) * (c.y - d.y) - (a.y - b.y) * (c.x - d.x);
    if (std::abs(det) <= 10e-8)
        return std::nullopt;
    const double ab = a.x * b.y - a.y * b.x, cd = c.x * d.y - c.y * d.x;
    return Vec2{((c.x - d.x) * ab - (a.x - b.x) * cd) / det,
                ((c.y - d.y) * ab - (a.y - b.y) * cd) / det};
}

/// Whether p lies on the segment a-b.
bool on_segment(Vec2 p, Vec2 a, Vec2 b) {
    if (cross(b - a, p - a) != 0.0)
        return false;
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

}  // namespace

ClcsFrame::ClcsFrame(const std::vector<Vec2>& reference) {
    const std::vector<Vec2> p = extended(reference);
    const std::size_t n = p.size();
    for (std::size_t i = 1; i < n; ++i) {
        if (!(eigen_norm(p[i] - p[i - 1]) > 0.0))
            throw std::invalid_argument("reference points " + std::to_string(i - 1) + " and " +
                                        std::to_string(i) + " coincide");
    }
    seg_s_.push_back(0.0);
    auto add = [&](Vec2 a, Vec2 b, Vec2 ta, Vec2 tb) {
        Segment g;
        g.p1 = a;
        g.p2 = b;
        g.t1 = normalized(ta);
        g.t2 = normalized(tb);
        g.tangent = normalized(b - a);
        g.length = eigen_norm(a - b);
        const Vec2 nrm{-g.tangent.y, g.tangent.x};
        // The vertex tangents in the segment frame (x along the chord, y to its left).
        const Vec2 l1 = normalized(Vec2{dot(g.tangent, g.t1), dot(nrm, g.t1)});
        const Vec2 l2 = normalized(Vec2{dot(g.tangent, g.t2), dot(nrm, g.t2)});
        g.m1 = l1.y / l1.x;
        g.m2 = l2.y / l2.x;
        segments_.push_back(g);
        seg_s_.push_back(seg_s_.back() + g.length);
    };
    add(p[0], p[1], p[1] - p[0], p[2] - p[0]);
    for (std::size_t i = 1; i + 2 < n; ++i)
        add(p[i], p[i + 1], p[i + 1] - p[i - 1], p[i + 2] - p[i]);
    add(p[n - 2], p[n - 1], p[n - 1] - p[n - 3], p[n - 1] - p[n - 2]);
    build_domain(vertex_curvature(p));
}

void ClcsFrame::build_domain(const std::vector<double>& curvature) {
    // The normal at each segment's end vertex, as long as the curvature allows on the inner
    // side; the crossings of consecutive normals bound the band on each side.
    auto normal_end = [&](std::size_t i) {
        const Vec2 t = segments_[i].t2;
        return Vec2{-t.y, t.x};
    };
    auto normal_line = [&](std::size_t i, Vec2& lo, Vec2& hi) {
        const double k = curvature[i + 1];
        const double radius = std::abs(k) <= 1e-8 ? 1e8 : 1.0 / std::abs(k);
        const double inner = std::min(radius, kLimit) + kEps, outer = kLimit + kEps;
        const double pos = k >= 0.0 ? inner : outer, neg = k >= 0.0 ? outer : inner;
        lo = segments_[i].p2 - neg * normal_end(i);
        hi = segments_[i].p2 + pos * normal_end(i);
    };
    double left = kLimit, right = -kLimit;
    for (std::size_t i = 0; i + 1 < segments_.size(); ++i) {
        Vec2 a, b, c, d;
        normal_line(i, a, b);
        normal_line(i + 1, c, d);
        const auto x = line_intersection(a, b, c, d);
        if (!x)
            continue;
        const Vec2 to = *x - segments_[i].p2;
        const double dist = std::copysign(1.0, dot(normal_end(i), to)) * eigen_norm(to);
        if (dist > 0.0 && dist < left)
            left = dist - kEps > 0.0 ? dist - kEps : dist;
        else if (dist < 0.0 && dist > right)
            right = dist + kEps < 0.0 ? dist + kEps : dist;
    }
    std::vector<Vec2> upper, lower;
    for (std::size_t i = 0; i + 1 < segments_.size(); ++i) {
        upper.push_back(segments_[i].p2 + left * normal_end(i));
        lower.push_back(segments_[i].p2 + right * normal_end(i));
    }
    domain_ = upper;
    domain_.insert(domain_.end(), lower.rbegin(), lower.rend());
    min_x_ = max_x_ = domain_[0].x;
    min_y_ = max_y_ = domain_[0].y;
    for (const Vec2 q : domain_) {
        min_x_ = std::min(min_x_, q.x);
        max_x_ = std::max(max_x_, q.x);
        min_y_ = std::min(min_y_, q.y);
        max_y_ = std::max(max_y_, q.y);
    }
}

bool ClcsFrame::contains(Vec2 p) const {
    if (p.x < min_x_ || p.x > max_x_ || p.y < min_y_ || p.y > max_y_)
        return false;
    // Covered by the border ring: on an edge, or a nonzero winding number (Boost.Geometry's
    // default point-in-polygon strategy). Where the band of a sharply bent reference overlaps
    // itself the ring crosses itself, and a point there winds twice: inside, although the
    // crossing (even-odd) rule would call it outside.
    int winding = 0;
    for (std::size_t i = 0; i < domain_.size(); ++i) {
        const Vec2 a = domain_[i], b = domain_[(i + 1) % domain_.size()];
        if (on_segment(p, a, b))
            return true;
        const double side = cross(b - a, p - a);
        if (a.y <= p.y) {
            if (b.y > p.y && side > 0.0)
                ++winding;
        } else if (b.y <= p.y && side < 0.0) {
            --winding;
        }
    }
    return winding != 0;
}

curvilinear::FrenetPoint ClcsFrame::to_frenet(Vec2 p) const {
    if (!is_finite(p))
        return {0.0, 0.0, curvilinear::FrameStatus::not_finite};
    if (!contains(p))
        return {0.0, 0.0, curvilinear::FrameStatus::too_far_lateral};
    double best_d = std::numeric_limits<double>::infinity();
    double best_s = 0.0;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const Segment& g = segments_[i];
        const Vec2 w = p - g.p1;
        const double x = g.tangent.x * w.x + g.tangent.y * w.y;
        const double y = -g.tangent.y * w.x + g.tangent.x * w.y;
        const double divider = g.length - y * (g.m2 - g.m1);
        if (!(std::abs(divider) > 0.0))
            continue;
        const double lambda = (x + y * g.m1) / divider;
        if (!(lambda + 1e-7 >= 0.0 && lambda - 1e-7 <= 1.0))
            continue;
        const Vec2 foot = lambda * g.p2 + (1.0 - lambda) * g.p1;
        double d = eigen_norm(p - foot);
        if (y < 0.0)
            d = -d;
        if (std::abs(d) < std::abs(best_d)) {
            best_d = d;
            best_s = seg_s_[i] + lambda * g.length;
        }
    }
    if (!std::isfinite(best_d))
        return {0.0, 0.0, curvilinear::FrameStatus::too_far_lateral};
    return {best_s, best_d, curvilinear::FrameStatus::ok};
}

double ClcsFrame::tangent_angle(double s) const {
    // The segment whose start is the last one below s (s on a joint belongs to the earlier one).
    auto it = std::lower_bound(seg_s_.begin(), seg_s_.end(), s);
    std::size_t i = it == seg_s_.begin() ? 0 : static_cast<std::size_t>(it - seg_s_.begin()) - 1;
    i = std::min(i, segments_.size() - 1);
    const Segment& g = segments_[i];
    const double lambda = (s - seg_s_[i]) / g.length;
    const Vec2 t = lambda * g.t2 + (1.0 - lambda) * g.t1;
    return std::atan2(t.y, t.x);
}

}  // namespace frenetix::costs
