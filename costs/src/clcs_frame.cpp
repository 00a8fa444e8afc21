#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <costs/clcs_frame.hpp>

namespace frenetix::costs {

namespace {

constexpr double kEps2 = 0.01;  // the checker's reference extension step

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

}  // namespace

ClcsFrame::ClcsFrame(const std::vector<Vec2>& reference)
    : domain_(reference, curvilinear::FrameConfig{20.0, 0.01}) {
    const std::vector<Vec2> p = extended(reference);
    const std::size_t n = p.size();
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
}

curvilinear::FrenetPoint ClcsFrame::to_frenet(Vec2 p) const {
    curvilinear::FrenetPoint f = domain_.to_frenet(p);
    if (f.status != curvilinear::FrameStatus::ok)
        return f;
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
