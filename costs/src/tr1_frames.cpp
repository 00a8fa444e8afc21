#include "tr1_frames.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <frenetix/common/polyline.hpp>

namespace frenetix::costs {

std::vector<Vec2> chaikin(const std::vector<Vec2>& p) {
    std::vector<Vec2> out{p.front()};
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        out.push_back(0.75 * p[i] + 0.25 * p[i + 1]);
        out.push_back(0.25 * p[i] + 0.75 * p[i + 1]);
    }
    out.push_back(p.back());
    return out;
}

std::vector<Vec2> resample(const std::vector<Vec2>& p, int n) {
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t i = 1; i < p.size(); ++i)
        s[i] = s[i - 1] + distance(p[i - 1], p[i]);
    std::vector<Vec2> out;
    std::size_t j = 0;
    for (int k = 0; k < n; ++k) {
        const double t = s.back() * k / (n - 1);
        while (j + 2 < s.size() && s[j + 1] < t)
            ++j;
        const double u = std::clamp((t - s[j]) / std::max(s[j + 1] - s[j], 1e-12), 0.0, 1.0);
        out.push_back(p[j] + u * (p[j + 1] - p[j]));
    }
    return out;
}

namespace {

/// Unit vector from b to a; nullopt for coincident points.
std::optional<Vec2> away(Vec2 a, Vec2 b) {
    const double len = distance(a, b);
    if (!(len > 0.0))
        return std::nullopt;
    return (1.0 / len) * (a - b);
}

/// The polyline extended by `offset` along its end directions, smoothed and resampled at
/// <= `spacing`.
std::optional<std::vector<Vec2>> smoothed(std::vector<Vec2> line, double offset, double spacing) {
    if (line.size() < 2)
        return std::nullopt;
    const auto d0 = away(line[0], line[1]);
    const auto d1 = away(line.back(), line[line.size() - 2]);
    if (!d0 || !d1)
        return std::nullopt;
    line.insert(line.begin(), line.front() + offset * *d0);
    line.push_back(line.back() + offset * *d1);
    for (int i = 0; i < 3; ++i)
        line = chaikin(line);
    const int n = static_cast<int>(std::ceil(polyline_length(line) / spacing + 1.0));
    return resample(line, std::max(n, 3));
}

std::optional<ClcsFrame> frame_of(const std::vector<Vec2>& line) {
    try {
        return ClcsFrame(line);
    } catch (const std::invalid_argument&) {
        return std::nullopt;
    }
}

/// numpy.isclose(a, b).all() with its defaults (rtol 1e-5 of |b|, atol 1e-8).
bool is_close(Vec2 a, Vec2 b) {
    return std::abs(a.x - b.x) <= 1e-8 + 1e-5 * std::abs(b.x) &&
           std::abs(a.y - b.y) <= 1e-8 + 1e-5 * std::abs(b.y);
}

}  // namespace

std::optional<ClcsFrame> lanelet_run_frame(const scenario::Scenario& s,
                                           const std::vector<int>& lanes) {
    // Joined as commonroad-io's Lanelet.merge_lanelets joins them: a successor's first centre
    // vertex is dropped when its first left vertex is numpy-close to the predecessor's last.
    std::vector<Vec2> line;
    const scenario::Lanelet* prev = nullptr;
    for (int id : lanes) {
        const scenario::Lanelet* l = s.find_lanelet(id);
        const bool joined = prev != nullptr && !prev->left.points.empty() &&
                            !l->left.points.empty() &&
                            is_close(prev->left.points.back(), l->left.points.front());
        line.insert(line.end(), l->center.begin() + (joined ? 1 : 0), l->center.end());
        prev = l;
    }
    auto smooth = smoothed(std::move(line), 10.0, 2.5);
    if (!smooth)
        return std::nullopt;
    return frame_of(*smooth);
}

std::optional<ClcsFrame> alignment_frame(std::vector<Vec2> vertices) {
    auto smooth = smoothed(std::move(vertices), 2.0, 2.0);
    if (!smooth || smooth->size() < 2)
        return std::nullopt;
    std::vector<Vec2>& p = *smooth;
    for (int i = 0; i < 3; ++i) {
        p.insert(p.begin(), 2.0 * p[0] - p[1]);
        p.push_back(2.0 * p.back() - p[p.size() - 2]);
    }
    return frame_of(p);
}

}  // namespace frenetix::costs
