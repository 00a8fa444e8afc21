#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <frenetix/common/angle.hpp>
#include <frenetix/curvilinear/frame.hpp>

namespace frenetix::curvilinear {

std::string_view to_string(FrameStatus s) {
    switch (s) {
        case FrameStatus::ok:
            return "ok";
        case FrameStatus::before_start:
            return "before_start";
        case FrameStatus::beyond_end:
            return "beyond_end";
        case FrameStatus::too_far_lateral:
            return "too_far_lateral";
        case FrameStatus::inside_curvature:
            return "inside_curvature";
        case FrameStatus::ambiguous:
            return "ambiguous";
        case FrameStatus::not_finite:
            return "not_finite";
    }
    return "?";
}

CurvilinearFrame::CurvilinearFrame(std::vector<Vec2> v, FrameConfig config) : config_(config) {
    const std::size_t n = v.size();
    if (n < 3) {
        throw std::invalid_argument("a curvilinear frame needs at least 3 points, got " +
                                    std::to_string(n));
    }
    if (!(config.lateral_limit > 0.0) || !(config.min_q > 0.0 && config.min_q < 1.0)) {
        throw std::invalid_argument("frame config: lateral_limit must be > 0 and min_q in (0, 1)");
    }
    s_.resize(n);
    x_.resize(n);
    y_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_finite(v[i])) {
            throw std::invalid_argument("reference point " + std::to_string(i) + " is not finite");
        }
        x_[i] = v[i].x;
        y_[i] = v[i].y;
        if (i > 0) {
            const double len = distance(v[i - 1], v[i]);
            if (!(len > 1e-9)) {
                throw std::invalid_argument("reference points " + std::to_string(i - 1) + " and " +
                                            std::to_string(i) + " coincide");
            }
            s_[i] = s_[i - 1] + len;
        }
        if (i > 0 && i + 1 < n) {
            const Vec2 a = v[i] - v[i - 1];
            const Vec2 b = v[i + 1] - v[i];
            if (dot(a, b) <= 0.0) {
                throw std::invalid_argument("reference turns by 90 degrees or more at point " +
                                            std::to_string(i));
            }
        }
    }
    mean_spacing_ = s_.back() / static_cast<double>(n - 1);

    // Heading: direction of the chord from the previous to the next vertex (the tangent of the
    // circle through three points when they are equally spaced); one-sided at the ends.
    theta_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = v[i == 0 ? 0 : i - 1];
        const Vec2 b = v[i + 1 == n ? n - 1 : i + 1];
        theta_[i] = std::atan2(b.y - a.y, b.x - a.x);
        if (i > 0) {  // unwrap: keep successive headings within pi of each other
            while (theta_[i] - theta_[i - 1] > kPi)
                theta_[i] -= kTwoPi;
            while (theta_[i] - theta_[i - 1] < -kPi)
                theta_[i] += kTwoPi;
        }
    }
    // Curvature: Menger curvature of three consecutive points (exact for points on a circle).
    kappa_.resize(n);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vec2 a = v[i - 1], b = v[i], c = v[i + 1];
        kappa_[i] = 2.0 * cross(b - a, c - b) / (distance(a, b) * distance(b, c) * distance(a, c));
    }
    kappa_[0] = kappa_[1];
    kappa_[n - 1] = kappa_[n - 2];
    dkappa_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i == 0 ? 0 : i - 1;
        const std::size_t hi = i + 1 == n ? n - 1 : i + 1;
        dkappa_[i] = (kappa_[hi] - kappa_[lo]) / (s_[hi] - s_[lo]);
    }
    nx_.resize(n);
    ny_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        nx_[i] = -std::sin(theta_[i]);
        ny_[i] = std::cos(theta_[i]);
    }
    build_grid();
    build_domain();
}

void CurvilinearFrame::build_domain() {
    const std::size_t n = size();
    extent_left_.assign(n, config_.lateral_limit);
    extent_right_.assign(n, config_.lateral_limit);
    probe_extents();
    limit_by_clearance();
}

double CurvilinearFrame::probed_extent(std::size_t i, double side) const {
    // A preimage counts as the vertex's own while its s stays within a few segments of it.
    const double local = std::max(2.0 * mean_spacing_, 0.5);
    auto good = [&](double d) {
        if (1.0 - kappa_[i] * side * d < config_.min_q) {
            return false;
        }
        const Vec2 p{x_[i] + side * d * nx_[i], y_[i] + side * d * ny_[i]};
        const FrenetPoint f = nearest_preimage(p);
        return f.status == FrameStatus::ok && std::abs(f.s - s_[i]) <= local;
    };
    // Outward in 1 m steps to the first bad offset, then bisection to ~3 cm.
    const double step = std::min(1.0, config_.lateral_limit);
    double lo = 0.0;
    double hi = -1.0;
    for (int m = 1; m * step <= config_.lateral_limit + 1e-9; ++m) {
        if (!good(m * step)) {
            hi = m * step;
            break;
        }
        lo = m * step;
    }
    if (hi <= 0.0)
        return config_.lateral_limit;
    for (int it = 0; it < 5; ++it) {
        const double mid = 0.5 * (lo + hi);
        (good(mid) ? lo : hi) = mid;
    }
    return lo;
}

void CurvilinearFrame::probe_extents() {
    // Sample every ~2 m of path (the medial axis moves slowly); the vertices in between take the
    // smaller extent of the two samples around them.
    const std::size_t n = size();
    const std::size_t stride =
        std::max<std::size_t>(1, static_cast<std::size_t>(1.0 / mean_spacing_));
    std::vector<std::size_t> samples;
    for (std::size_t i = 0; i < n; i += stride) {
        samples.push_back(i);
    }
    if (samples.back() != n - 1) {
        samples.push_back(n - 1);
    }
    for (int side_index = 0; side_index < 2; ++side_index) {
        const double side = side_index == 0 ? 1.0 : -1.0;
        std::vector<double>& extent = side_index == 0 ? extent_left_ : extent_right_;
        std::vector<double> at_sample(samples.size());
        for (std::size_t k = 0; k < samples.size(); ++k)
            at_sample[k] = probed_extent(samples[k], side);
        for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
            const double e = std::min(at_sample[k], at_sample[k + 1]);
            for (std::size_t i = samples[k]; i <= samples[k + 1]; ++i) {
                extent[i] = std::min(extent[i], e);
            }
        }
    }
}

void CurvilinearFrame::limit_by_clearance() {
    // Where the path crosses (or nearly touches) another part of itself, the probes, taken every
    // ~2 m and from 1 m out, can miss the crossing. Every vertex therefore also keeps within half
    // its clearance: the distance to the nearest part of the path that is not its own
    // neighbourhood (an arc length more than twice the distance plus 2 m away, which a path can
    // only reach by leaving and coming back). Inside half the clearance the nearest preimage is
    // the vertex's own part.
    for (std::size_t i = 0; i < size(); ++i) {
        const Vec2 p{x_[i], y_[i]};
        const auto cx = static_cast<std::int64_t>((p.x - grid_x0_) / cell_);
        const auto cy = static_cast<std::int64_t>((p.y - grid_y0_) / cell_);
        if (cx < 0 || cy < 0 || cx >= grid_nx_ || cy >= grid_ny_)
            continue;
        const auto c = static_cast<std::size_t>(cy * grid_nx_ + cx);
        // Per side: a part of the path on one side of the tangent limits that side; one that
        // passes through (endpoints on both sides) limits both.
        double clear_left = 2.0 * config_.lateral_limit, clear_right = clear_left;
        const Vec2 tangent{std::cos(theta_[i]), std::sin(theta_[i])};
        auto side_of = [&](Vec2 v) { return tangent.x * (v.y - p.y) - tangent.y * (v.x - p.x); };
        for (const std::uint32_t j : cells_.items(c)) {
            const Vec2 a{x_[j], y_[j]}, b{x_[j + 1], y_[j + 1]};
            const Vec2 ab = b - a;
            const double len2 = ab.x * ab.x + ab.y * ab.y;
            const double t =
                len2 > 0.0 ? std::clamp(((p - a).x * ab.x + (p - a).y * ab.y) / len2, 0.0, 1.0)
                           : 0.0;
            const Vec2 q = a + t * ab;
            const double dist = std::hypot(p.x - q.x, p.y - q.y);
            const double s_q = s_[j] + t * (s_[j + 1] - s_[j]);
            if (std::abs(s_q - s_[i]) <= 2.0 * dist + 2.0)
                continue;
            const double sa = side_of(a), sb = side_of(b);
            if (sa >= 0.0 || sb >= 0.0)
                clear_left = std::min(clear_left, dist);
            if (sa <= 0.0 || sb <= 0.0)
                clear_right = std::min(clear_right, dist);
        }
        extent_left_[i] = std::min(extent_left_[i], 0.5 * clear_left);
        extent_right_[i] = std::min(extent_right_[i], 0.5 * clear_right);
    }
}

double CurvilinearFrame::lateral_extent(double s, bool left) const {
    const std::size_t i = segment_of(s);
    const auto& e = left ? extent_left_ : extent_right_;
    return std::min(e[i], e[i + 1]);
}

FrameStatus CurvilinearFrame::classify(double s, double d) const {
    if (std::abs(d) > config_.lateral_limit) {
        return FrameStatus::too_far_lateral;
    }
    const std::size_t i = segment_of(s);
    const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
    const double kappa = kappa_[i] + t * (kappa_[i + 1] - kappa_[i]);
    if (1.0 - kappa * d < config_.min_q) {
        return FrameStatus::inside_curvature;
    }
    if (std::abs(d) > lateral_extent(s, d > 0.0)) {
        // Within the limit and off the curvature centre here: the extent was cut either by the
        // curvature of a neighbouring vertex or by another part of the path.
        const double q_min = 1.0 - std::max(kappa_[i] * d, kappa_[i + 1] * d);
        return q_min < config_.min_q ? FrameStatus::inside_curvature : FrameStatus::ambiguous;
    }
    return FrameStatus::ok;
}

void CurvilinearFrame::build_grid() {
    const double grow = config_.lateral_limit;
    const auto [xmin, xmax] = std::minmax_element(x_.begin(), x_.end());
    const auto [ymin, ymax] = std::minmax_element(y_.begin(), y_.end());
    cell_ = std::max(config_.lateral_limit / 2.0, 1.0);
    grid_x0_ = *xmin - grow;
    grid_y0_ = *ymin - grow;
    grid_nx_ = static_cast<std::int64_t>((*xmax - *xmin + 2 * grow) / cell_) + 1;
    grid_ny_ = static_cast<std::int64_t>((*ymax - *ymin + 2 * grow) / cell_) + 1;
    const std::size_t cells = static_cast<std::size_t>(grid_nx_ * grid_ny_);
    auto for_cells = [&](std::size_t seg, auto&& f) {
        const double x0 = std::min(x_[seg], x_[seg + 1]) - grow;
        const double x1 = std::max(x_[seg], x_[seg + 1]) + grow;
        const double y0 = std::min(y_[seg], y_[seg + 1]) - grow;
        const double y1 = std::max(y_[seg], y_[seg + 1]) + grow;
        const auto cx0 = static_cast<std::int64_t>((x0 - grid_x0_) / cell_);
        const auto cx1 = std::min(grid_nx_ - 1, static_cast<std::int64_t>((x1 - grid_x0_) / cell_));
        const auto cy0 = static_cast<std::int64_t>((y0 - grid_y0_) / cell_);
        const auto cy1 = std::min(grid_ny_ - 1, static_cast<std::int64_t>((y1 - grid_y0_) / cell_));
        for (auto cy = std::max<std::int64_t>(cy0, 0); cy <= cy1; ++cy) {
            for (auto cx = std::max<std::int64_t>(cx0, 0); cx <= cx1; ++cx) {
                f(static_cast<std::size_t>(cy * grid_nx_ + cx));
            }
        }
    };
    cells_.build(cells, size() - 1, for_cells);
}

double CurvilinearFrame::max_abs_kappa() const {
    double m = 0.0;
    for (double k : kappa_)
        m = std::max(m, std::abs(k));
    return m;
}

double CurvilinearFrame::max_abs_dkappa() const {
    double m = 0.0;
    for (double k : dkappa_)
        m = std::max(m, std::abs(k));
    return m;
}

std::size_t CurvilinearFrame::segment_of(double s) const {
    const std::size_t last = size() - 2;
    if (!(s > 0.0))
        return 0;
    if (s >= s_.back())
        return last;
    // Vertices are nearly equally spaced: start from the proportional guess, then step.
    auto i =
        static_cast<std::size_t>(std::min<double>(s / mean_spacing_, static_cast<double>(last)));
    while (i > 0 && s_[i] > s)
        --i;
    while (i < last && s_[i + 1] <= s)
        ++i;
    return i;
}

ReferenceSample CurvilinearFrame::at(double s) const {
    s = std::clamp(s, 0.0, s_.back());
    const std::size_t i = segment_of(s);
    const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
    ReferenceSample r;
    r.position = {x_[i] + t * (x_[i + 1] - x_[i]), y_[i] + t * (y_[i + 1] - y_[i])};
    r.theta = theta_[i] + t * (theta_[i + 1] - theta_[i]);
    r.kappa = kappa_[i] + t * (kappa_[i + 1] - kappa_[i]);
    r.dkappa = dkappa_[i] + t * (dkappa_[i + 1] - dkappa_[i]);
    return r;
}

Station CurvilinearFrame::station(double s) const {
    Station st;
    st.s = s;
    if (!std::isfinite(s)) {
        st.status = FrameStatus::not_finite;
        return st;
    }
    if (s < 0.0) {
        st.status = FrameStatus::before_start;
        return st;
    }
    if (s > s_.back()) {
        st.status = FrameStatus::beyond_end;
        return st;
    }
    const std::size_t i = segment_of(s);
    const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
    st.segment = i;
    st.ref.kappa = kappa_[i] + t * (kappa_[i + 1] - kappa_[i]);
    st.ref.position = {x_[i] + t * (x_[i + 1] - x_[i]), y_[i] + t * (y_[i + 1] - y_[i])};
    st.ref.theta = theta_[i] + t * (theta_[i + 1] - theta_[i]);
    st.ref.dkappa = dkappa_[i] + t * (dkappa_[i + 1] - dkappa_[i]);
    st.nx = nx_[i] + t * (nx_[i + 1] - nx_[i]);
    st.ny = ny_[i] + t * (ny_[i + 1] - ny_[i]);
    st.n_norm = std::sqrt(st.nx * st.nx + st.ny * st.ny);
    st.extent_left = std::min(extent_left_[i], extent_left_[i + 1]);
    st.extent_right = std::min(extent_right_[i], extent_right_[i + 1]);
    return st;
}

FrameStatus CurvilinearFrame::place(const Station& st, double d, Vec2& out) const {
    if (!std::isfinite(d)) {
        return FrameStatus::not_finite;  // every comparison below would pass a NaN
    }
    if (std::abs(d) > config_.lateral_limit) {
        return FrameStatus::too_far_lateral;
    }
    if (1.0 - st.ref.kappa * d < config_.min_q) {
        return FrameStatus::inside_curvature;
    }
    if (std::abs(d) > (d > 0.0 ? st.extent_left : st.extent_right)) {
        return classify(st.s, d);
    }
    const double scale = d / st.n_norm;
    out = {st.ref.position.x + scale * st.nx, st.ref.position.y + scale * st.ny};
    return FrameStatus::ok;
}

FrameStatus CurvilinearFrame::evaluate(double s, double d, Vec2& out, ReferenceSample& ref) const {
    if (!std::isfinite(d)) {
        return FrameStatus::not_finite;  // before the station's verdict on s, as it always was
    }
    const Station st = station(s);
    if (st.status != FrameStatus::ok) {
        return st.status;
    }
    const FrameStatus status = place(st, d, out);
    ref = st.ref;
    return status;
}

FrameStatus CurvilinearFrame::to_cartesian(double s, double d, Vec2& out) const {
    ReferenceSample ignored;
    return evaluate(s, d, out, ignored);
}

FrenetPoint CurvilinearFrame::to_frenet(Vec2 p) const {
    if (!is_finite(p)) {
        return {0.0, 0.0, FrameStatus::not_finite};
    }
    FrenetPoint f = nearest_preimage(p);
    if (f.status == FrameStatus::ok) {
        f.status = classify(f.s, f.d);
    }
    return f;
}

FrenetPoint CurvilinearFrame::nearest_preimage(Vec2 p) const {
    // Compared as doubles first: a far-off point (1e300) must not overflow the integer cast.
    const double fx = std::floor((p.x - grid_x0_) / cell_);
    const double fy = std::floor((p.y - grid_y0_) / cell_);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(grid_nx_) &&
          fy < static_cast<double>(grid_ny_))) {
        return {0.0, 0.0, FrameStatus::too_far_lateral};
    }
    const auto cx = static_cast<std::int64_t>(fx);
    const auto cy = static_cast<std::int64_t>(fy);
    const std::size_t cell = static_cast<std::size_t>(cy * grid_nx_ + cx);
    const std::size_t last = size() - 2;
    constexpr double kTol = 1e-9;  // accepts roots a hair outside [0, 1] at shared vertices
    FrenetPoint best{0.0, std::numeric_limits<double>::infinity(), FrameStatus::too_far_lateral};
    bool before = false, beyond = false;
    for (const std::uint32_t i : cells_.items(cell)) {
        // Solve cross(n(t), p - r(t)) = 0 with r(t) = P_i + t D, n(t) = a + t b (unnormalised).
        const double ax = nx_[i], ay = ny_[i];
        const double bx = nx_[i + 1] - ax, by = ny_[i + 1] - ay;
        const double Dx = x_[i + 1] - x_[i], Dy = y_[i + 1] - y_[i];
        const double wx = p.x - x_[i], wy = p.y - y_[i];
        const double A = -(bx * Dy - by * Dx);
        const double B = (bx * wy - by * wx) - (ax * Dy - ay * Dx);
        const double C = ax * wy - ay * wx;
        double roots[2];
        int nroots = 0;
        if (std::abs(A) < 1e-12 * std::abs(B)) {
            if (B != 0.0)
                roots[nroots++] = -C / B;
        } else {
            const double disc = B * B - 4.0 * A * C;
            if (disc >= 0.0) {
                // Numerically stable pair of roots.
                const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
                roots[nroots++] = q / A;
                if (q != 0.0)
                    roots[nroots++] = C / q;
            }
        }
        for (int r = 0; r < nroots; ++r) {
            double t = roots[r];
            if (t < -kTol) {
                if (i == 0 && t > -1e6)
                    before = true;
                continue;
            }
            if (t > 1.0 + kTol) {
                if (i == last && t < 1e6)
                    beyond = true;
                continue;
            }
            t = std::clamp(t, 0.0, 1.0);
            const double nxv = ax + t * bx, nyv = ay + t * by;
            const double d = ((wx - t * Dx) * nxv + (wy - t * Dy) * nyv) / std::hypot(nxv, nyv);
            if (std::abs(d) > config_.lateral_limit)
                continue;
            const double s = s_[i] + t * (s_[i + 1] - s_[i]);
            if (std::abs(d) < std::abs(best.d)) {
                best = {s, d, FrameStatus::ok};
            }
        }
    }
    if (best.status != FrameStatus::ok) {
        if (before)
            return {0.0, 0.0, FrameStatus::before_start};
        if (beyond)
            return {0.0, 0.0, FrameStatus::beyond_end};
        return {0.0, 0.0, FrameStatus::too_far_lateral};
    }
    return best;
}

void CurvilinearFrame::to_cartesian(std::span<const double> s, std::span<const double> d,
                                    std::span<double> x, std::span<double> y,
                                    std::span<FrameStatus> status) const {
    for (std::size_t k = 0; k < s.size(); ++k) {
        Vec2 p{};
        status[k] = to_cartesian(s[k], d[k], p);
        x[k] = p.x;
        y[k] = p.y;
    }
}

void CurvilinearFrame::to_frenet(std::span<const double> x, std::span<const double> y,
                                 std::span<double> s, std::span<double> d,
                                 std::span<FrameStatus> status) const {
    for (std::size_t k = 0; k < x.size(); ++k) {
        const FrenetPoint f = to_frenet(Vec2{x[k], y[k]});
        s[k] = f.s;
        d[k] = f.d;
        status[k] = f.status;
    }
}

}  // namespace frenetix::curvilinear
